# The idealised force pass that the solver's throughput is compared with (issue 5).
add_executable(sphIdealPass idealForcePass.cpp)
target_link_libraries(sphIdealPass PRIVATE sphCore)
