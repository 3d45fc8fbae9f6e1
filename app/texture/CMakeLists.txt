# texture: images made in code (checker, uv_grid, bricks, noise, the gradient sky).
add_library(sp_texture STATIC procedural_textures.cpp)
target_link_libraries(sp_texture PUBLIC sp_core glm::glm)
