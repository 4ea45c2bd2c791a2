# The target name sphDictionary is taken by the dictionary library, so the
# executable target is sphDictionaryApp; the binary is still bin/sphDictionary.
add_executable(sphDictionaryApp sphDictionary.cpp DictionaryEntry.cpp)
set_target_properties(sphDictionaryApp PROPERTIES OUTPUT_NAME sphDictionary)
target_link_libraries(sphDictionaryApp PRIVATE sphCore)
