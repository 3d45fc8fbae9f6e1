# Benchmarks (configure with -DSP_BUILD_BENCH=ON). See docs/performance.md.
add_executable(minimal_egl minimal/minimal_egl.cpp)
target_link_libraries(minimal_egl PRIVATE PkgConfig::EPOXY glm::glm ${STB_LIBRARY})
target_include_directories(minimal_egl PRIVATE ${STB_INCLUDE_DIR})

add_executable(reload_latency reload_latency.cpp)

# Texturing features per frame (issue #5): parallax modes and steps, anisotropy.
find_package(benchmark REQUIRED)
add_executable(texture_bench texture_bench.cpp)
target_link_libraries(texture_bench PRIVATE sp_render sp_platform sp_scene sp_io benchmark::benchmark)

# The model import's child process against importing in process (issue #9).
add_executable(model_import_bench model_import_bench.cpp)
target_link_libraries(model_import_bench PRIVATE sp_io benchmark::benchmark)
target_compile_definitions(model_import_bench PRIVATE SP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Scenes of several objects (issue #10): objects vs one merged mesh, instancing, submit cost, picking.
add_executable(objects_bench objects_bench.cpp)
target_link_libraries(objects_bench PRIVATE sp_render sp_platform sp_scene sp_io sp_geometry benchmark::benchmark)

# assimp's bare import (aiProcess_Triangulate only), the reference of bench/model_bench.sh (issue #11).
add_executable(assimp_bare assimp_bare.cpp)
target_link_libraries(assimp_bare PRIVATE assimp::assimp)

# tinyobjloader's parse, beside it when installed (libtinyobjloader-dev, scripts/setup.sh).
find_path(TINYOBJ_INCLUDE_DIR tiny_obj_loader.h)
find_library(TINYOBJ_LIBRARY tinyobjloader)
if(TINYOBJ_INCLUDE_DIR AND TINYOBJ_LIBRARY)
  add_executable(tinyobj_bare tinyobj_bare.cpp)
  target_include_directories(tinyobj_bare PRIVATE ${TINYOBJ_INCLUDE_DIR})
  target_link_libraries(tinyobj_bare PRIVATE ${TINYOBJ_LIBRARY})
endif()

add_executable(inspector_bench inspector_bench.cpp)
target_link_libraries(inspector_bench PRIVATE sp_render sp_platform sp_scene sp_io benchmark::benchmark)
