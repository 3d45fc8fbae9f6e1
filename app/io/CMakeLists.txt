# io: files in and out: models (assimp, our OBJ reader), images (stb), PNG (libpng), watching, lessons.
add_library(sp_io STATIC
  lesson_list.cpp model_loader.cpp model_import_sandbox.cpp mesh_source.cpp png_writer.cpp resource_paths.cpp
  file_watcher.cpp file_listing.cpp image_loader.cpp png_reader.cpp obj_reader.cpp ply_reader.cpp stl_reader.cpp chunked_input.cpp load_progress.cpp)
target_link_libraries(sp_io PUBLIC sp_core sp_scene sp_geometry sp_texture Threads::Threads
  PRIVATE ${STB_LIBRARY} assimp::assimp PNG::PNG)
target_include_directories(sp_io PRIVATE ${STB_INCLUDE_DIR})
