# window: the front end with a GLFW window and Dear ImGui panels over the same renderer. Never headless/.
add_library(sp_window STATIC window_app.cpp ui_layer.cpp inspector_tool.cpp magnifier.cpp preset_session.cpp shader_editor.cpp
  key_commands.cpp renderer_views.cpp split_view.cpp window_panels.cpp mouse_input.cpp scene_sync.cpp live_reload.cpp
  frame_timing.cpp close_prompt.cpp window_settings.cpp ui_scale.cpp vertex_tool.cpp playback.cpp)
target_link_libraries(sp_window PUBLIC sp_scene PRIVATE sp_render sp_platform_window sp_ui sp_io
  PkgConfig::IMGUI PkgConfig::GLFW PkgConfig::TOMLPP)
