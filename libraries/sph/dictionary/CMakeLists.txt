# OpenFOAM-style dictionary reader: tokenizer, tree, typed access, errors.
add_library(sphDictionary SHARED
  Tokenizer.cpp
  Dictionary.cpp
  DictionaryParser.cpp
  DictionaryAccess.cpp
)
target_include_directories(sphDictionary PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/libraries> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sphDictionary PUBLIC Eigen3::Eigen)
target_compile_features(sphDictionary PUBLIC cxx_std_17)
