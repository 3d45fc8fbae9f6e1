# scene: the one scene state, the preset schema and the TOML front end (toml++ stays private).
add_library(sp_scene STATIC scene.cpp file_material.cpp schema.cpp preset.cpp preset_merge.cpp animation.cpp)
target_link_libraries(sp_scene PUBLIC sp_core PRIVATE PkgConfig::TOMLPP)
