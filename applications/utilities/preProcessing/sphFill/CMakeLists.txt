add_executable(sphFill sphFill.cpp FillCase.cpp)
target_link_libraries(sphFill PRIVATE sphGeometry)
