add_executable(seepageSph seepageSph.cpp)
target_link_libraries(seepageSph PRIVATE sphCore)
