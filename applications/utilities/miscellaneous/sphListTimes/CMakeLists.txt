add_executable(sphListTimes sphListTimes.cpp)
target_link_libraries(sphListTimes PRIVATE sphCore)
