add_executable(liquidSph liquidSph.cpp)
target_link_libraries(liquidSph PRIVATE sphCore sphParallel)
