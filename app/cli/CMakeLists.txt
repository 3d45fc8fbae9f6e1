# cli: the command line, choosing the front end. The version and git revision are regenerated at every
# build (cmake/version_info.cmake).
add_custom_target(sp_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/version_info.cpp -P ${PROJECT_SOURCE_DIR}/cmake/version_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version_info.cpp)
add_library(sp_cli STATIC command_line.cpp run_mode.cpp option_suggestion.cpp ${CMAKE_BINARY_DIR}/generated/version_info.cpp)
add_dependencies(sp_cli sp_version_info)
target_link_libraries(sp_cli PUBLIC sp_core sp_scene sp_headless sp_window PRIVATE sp_platform sp_io CLI11::CLI11)
