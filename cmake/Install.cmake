# The CMake package (find_package(soilSPH) gives soilSPH::sphCore,
# soilSPH::sphDictionary and soilSPH::sphGeometry), the environment script and
# the tutorials with their data.
include(CMakePackageConfigHelpers)
set(SPH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/soilSPH)
install(EXPORT soilSPHTargets NAMESPACE soilSPH:: DESTINATION ${SPH_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/soilSPHConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/soilSPHConfig.cmake INSTALL_DESTINATION ${SPH_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/soilSPHConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/soilSPHConfig.cmake ${PROJECT_BINARY_DIR}/soilSPHConfigVersion.cmake
        DESTINATION ${SPH_CMAKE_DIR})

configure_file(${PROJECT_SOURCE_DIR}/etc/bashrc.in ${PROJECT_BINARY_DIR}/etc/bashrc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/etc/bashrc DESTINATION ${CMAKE_INSTALL_SYSCONFDIR})

# Tutorials as committed: the scripts and the cases' system/ and constant/,
# without the results of runs in the source tree (what Allclean removes).
install(DIRECTORY tutorials data DESTINATION ${CMAKE_INSTALL_DATADIR}/soilSPH USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE
        PATTERN "*.pyc" EXCLUDE
        PATTERN "log.*" EXCLUDE
        PATTERN "VTK" EXCLUDE
        PATTERN "postProcessing" EXCLUDE
        PATTERN "*.png" EXCLUDE
        PATTERN "*.dat" EXCLUDE
        REGEX "/[a-z][A-Za-z]*\\.txt$" EXCLUDE  # results (fallingHead.txt ...), not CMakeLists.txt
        PATTERN ".*.writing" EXCLUDE
        PATTERN "build" EXCLUDE
        REGEX "/[0-9][^/]*$" EXCLUDE
        REGEX "/(aOverDp|improved_n|previous_n|absolute_|vanGenuchtenMualem_|n[0-9]|rings[0-9])[^/]*$" EXCLUDE
        REGEX "/plugins/exampleModels/(powerLaw|absolute)$" EXCLUDE)
