# ui: Dear ImGui panels that edit scene structs, the formula text, the offscreen labels.
add_library(sp_ui STATIC
  lighting_panels.cpp scene_panels.cpp tools_panels.cpp texture_panels.cpp objects_panel.cpp schema_widgets.cpp
  split_overlay.cpp offscreen_imgui.cpp inspector_panel.cpp formula_text.cpp ui_fonts.cpp shown_text.cpp)
target_link_libraries(sp_ui PUBLIC sp_scene sp_geometry sp_inspect glm::glm PkgConfig::IMGUI)
