# Each application is a folder with its own CMakeLists; they are thin mains over the library.
file(GLOB_RECURSE SPH_APP_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${SPH_APP_LISTS})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

# Install every application the folders above define (no list to keep).
foreach(list ${SPH_APP_LISTS})
  get_filename_component(dir ${list} DIRECTORY)
  get_property(apps DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  install(TARGETS ${apps} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
