add_executable(soilWaterSph soilWaterSph.cpp)
target_link_libraries(soilWaterSph PRIVATE sphCore)
