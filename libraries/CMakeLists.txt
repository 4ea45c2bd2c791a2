# The core libraries, shared so that plugin libraries (controlDict's libs) and
# the applications see one set of run-time selection tables, and so that every
# type's self-registration runs (a static archive drops the unreferenced files
# that hold them). Dictionary parsing is its own library so that utilities that
# only read dictionaries stay light.
add_subdirectory(sph/dictionary)

add_library(sphCore SHARED
    sph/app/Arguments.cpp
    sph/app/Libraries.cpp
    sph/core/RunTimeSelection.cpp
    sph/functionObjects/FunctionObject.cpp
    sph/functionObjects/FunctionObjectFactory.cpp
    sph/io/ParticleFile.cpp
    sph/io/VtkWriter.cpp
    sph/liquid/EquationOfState.cpp
    sph/liquid/LiquidProperties.cpp
    sph/parallel/Decomposition.cpp
    sph/parallel/Pstream.cpp
    sph/seepage/HeadSolver.cpp
    sph/seepage/SeepageControls.cpp
    sph/seepage/SeepageSolver.cpp
    sph/solver/CaseRunner.cpp
    sph/solver/LiquidSolver.cpp
    sph/solver/NewLiquidModel.cpp
    sph/soil/DragLaw.cpp
    sph/soil/ConductivityLaw.cpp
    sph/soil/ConstitutiveLaw.cpp
    sph/soil/GreenAmpt.cpp
    sph/soil/NewCoupledSoilWaterModel.cpp
    sph/soil/NewGranularModel.cpp
    sph/soil/NewSoilWaterModel.cpp
    sph/soil/PermeabilityLaw.cpp
    sph/soil/SkeletonProperties.cpp
    sph/soil/SoilProperties.cpp
    sph/soil/SoilWaterSolver.cpp
    sph/soil/SuctionLaw.cpp
    sph/soil/UnsaturatedSoil.cpp
    sph/solver/Schemes.cpp
    sph/time/TimeControl.cpp
    sph/time/TimeState.cpp
    sph/walls/WallBodies.cpp
    sph/walls/WallMotion.cpp
)
# Registered types: one file each, found by folder (no list to edit).
file(GLOB SPH_REGISTERED_TYPES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/sph/functionObjects/types/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sph/liquid/equationsOfState/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sph/walls/wallMotions/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sph/soil/conductivityLaws/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sph/soil/constitutiveLaws/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sph/soil/dragLaws/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sph/soil/permeabilityLaws/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sph/soil/suctionLaws/*.cpp)
target_sources(sphCore PRIVATE ${SPH_REGISTERED_TYPES})
target_include_directories(sphCore PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sphCore PUBLIC sphDictionary Eigen3::Eigen OpenMP::OpenMP_CXX Boost::program_options PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(sphCore PRIVATE -Wall -Wextra)
# Eigen and the standard headers every file of the library reads, parsed once.
target_precompile_headers(sphCore PRIVATE <Eigen/Core> <vector> <string> <map> <memory> <functional> <sstream>)
add_subdirectory(sph/geometry)

# The solvers' -parallel (issue 17): MPI where CMake finds it (OpenMPI from
# Debian), else a stub that refuses -parallel; the core never includes MPI.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(sphParallel SHARED sph/parallel/MpiCommunicator.cpp)
  target_link_libraries(sphParallel PUBLIC sphCore PRIVATE MPI::MPI_CXX)
  message(STATUS "soilSPH: MPI found: the solvers take -parallel")
else()
  add_library(sphParallel SHARED sph/parallel/NoMpi.cpp)
  target_link_libraries(sphParallel PUBLIC sphCore)
  message(STATUS "soilSPH: no MPI: the solvers refuse -parallel")
endif()
set(SOILSPH_HAVE_MPI ${MPI_CXX_FOUND} PARENT_SCOPE)

set_target_properties(sphDictionary sphCore sphGeometry sphParallel PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sphDictionary sphCore sphGeometry sphParallel EXPORT soilSPHTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY sph DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
