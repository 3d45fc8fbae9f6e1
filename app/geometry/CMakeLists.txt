# geometry: meshes on the CPU and the course's pure maths (the MVP matrices, the orbit camera).
add_library(sp_geometry STATIC mesh_data.cpp builtin_meshes.cpp tangent_space.cpp mesh_analysis.cpp
  transforms.cpp orbit_camera.cpp cube_map.cpp)
target_link_libraries(sp_geometry PUBLIC sp_core sp_scene glm::glm)
