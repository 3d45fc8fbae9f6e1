# gl: RAII GL objects, GLSL include expansion and program building. Links no file format library.
add_library(sp_gl STATIC gl_objects.cpp glsl_include.cpp scoped_state.cpp shader_program.cpp)
target_link_libraries(sp_gl PUBLIC sp_core PkgConfig::EPOXY)
