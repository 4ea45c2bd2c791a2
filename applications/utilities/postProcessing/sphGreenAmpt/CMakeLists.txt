add_executable(sphGreenAmpt sphGreenAmpt.cpp)
target_link_libraries(sphGreenAmpt PRIVATE sphCore)
