find_package(Catch2 REQUIRED)
include(Catch)

# One executable; tests/ mirrors libraries/sph/.
file(GLOB_RECURSE SPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_executable(sphTests testMain.cpp ${SPH_TEST_SOURCES})
target_link_libraries(sphTests PRIVATE sphCore Catch2::Catch2 ${VTK_LIBRARIES})
target_compile_definitions(sphTests PRIVATE SPH_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                            SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS sphTests MODULES ${VTK_LIBRARIES})
catch_discover_tests(sphTests PROPERTIES LABELS unit)
target_link_libraries(sphTests PRIVATE sphGeometry)
