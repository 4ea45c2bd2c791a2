# OpenFOAM-style dictionary reader: tokenizer, tree, typed access, errors.
add_library(sphDictionary STATIC
  Tokenizer.cpp
  Dictionary.cpp
)
target_include_directories(sphDictionary PUBLIC ${PROJECT_SOURCE_DIR}/libraries)
target_link_libraries(sphDictionary PUBLIC Eigen3::Eigen)
target_compile_features(sphDictionary PUBLIC cxx_std_17)
