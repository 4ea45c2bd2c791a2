# The core library. Dictionary parsing is its own target so that utilities
# that only read dictionaries stay light.
add_subdirectory(sph/dictionary)

add_library(sphCore STATIC
    sph/app/Arguments.cpp
    sph/functionObjects/FunctionObject.cpp
    sph/functionObjects/FunctionObjectFactory.cpp
    sph/io/ParticleFile.cpp
    sph/io/VtkWriter.cpp
    sph/liquid/LiquidProperties.cpp
    sph/solver/CaseRunner.cpp
    sph/solver/LiquidSolver.cpp
    sph/soil/GreenAmpt.cpp
    sph/soil/SoilProperties.cpp
    sph/soil/SoilWaterSolver.cpp
    sph/soil/UnsaturatedSoil.cpp
    sph/solver/Schemes.cpp
    sph/time/TimeControl.cpp
)
file(GLOB SPH_FUNCTION_OBJECTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sph/functionObjects/types/*.cpp)
target_sources(sphCore PRIVATE ${SPH_FUNCTION_OBJECTS})
target_include_directories(sphCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphCore PUBLIC sphDictionary Eigen3::Eigen OpenMP::OpenMP_CXX Boost::program_options)
target_compile_options(sphCore PUBLIC -Wall -Wextra)
add_subdirectory(sph/geometry)
