# core: the standard library and POSIX only (docs/architecture.md). Every target's include root is app/.
add_library(sp_core STATIC atomic_file.cpp bounded_read.cpp file_identity.cpp file_names.cpp private_folder.cpp program_name.cpp subprocess.cpp tree_copy.cpp utf8.cpp watchdog.cpp)
target_link_libraries(sp_core PUBLIC Threads::Threads)
target_include_directories(sp_core PUBLIC ${PROJECT_SOURCE_DIR}/app)
