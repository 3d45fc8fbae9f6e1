# render: the scene on the GPU and its frame; never GLFW, EGL or ImGui.
add_library(sp_render STATIC
  gpu_mesh.cpp program_cache.cpp uniform_table.cpp variant_flags.cpp offscreen_target.cpp renderer.cpp gizmos.cpp split_frame.cpp texture_set.cpp
  skybox.cpp texture_previews.cpp raster_state.cpp renderer_probe.cpp debug_overlays.cpp picker.cpp object_uniforms.cpp
  mesh_cache.cpp program_trial.cpp trial_worker.cpp scene_memory.cpp)
target_link_libraries(sp_render PUBLIC sp_gl sp_scene sp_geometry sp_io sp_texture)
