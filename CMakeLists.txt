cmake_minimum_required(VERSION 3.25)
project(shader_playground VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# No path of this machine in the program (debug info, __FILE__): source files are named from the
# project's root, generated ones from the build folder's, as reproducible builds do.
add_compile_options(-ffile-prefix-map=${PROJECT_SOURCE_DIR}/= -ffile-prefix-map=${PROJECT_BINARY_DIR}/=)

# Sanitizer builds (issue #9): SP_SANITIZE=ON builds everything with ASan +
# UBSan (scripts/test.sh runs the suite that way after the normal one);
# SP_FUZZ=ON is the clang libFuzzer build of tests/fuzz (scripts/fuzz.sh).
option(SP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(SP_SANITIZE OR SP_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(SP_SANITIZER_BUILD=1)
endif()
if(SP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
# Debian's libimgui.a already holds the GLFW and OpenGL3 backends.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glm REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
# libstb first on every link line: assimp's libdraco bundles its own copy of stb_image and exports
# its symbols, and the library loaded first wins. With draco ahead, every stbi_* call (libstb's own
# included) went to draco's unpatched copy instead of Debian's (seen with LD_DEBUG=bindings;
# tests/unit/hardening_test.cpp checks where stbi_load_from_file comes from).
link_libraries(-Wl,--push-state,--no-as-needed ${STB_LIBRARY} -Wl,--pop-state)

# One library per concern; target_link_libraries states who may use whom.
add_library(sp_core STATIC app/core/atomic_file.cpp app/core/bounded_read.cpp app/core/watchdog.cpp)
target_link_libraries(sp_core PUBLIC Threads::Threads)
target_include_directories(sp_core PUBLIC app)

add_library(sp_scene STATIC app/scene/scene.cpp app/scene/file_material.cpp app/scene/schema.cpp app/scene/preset.cpp
  app/scene/animation.cpp)
target_link_libraries(sp_scene PUBLIC sp_core PRIVATE PkgConfig::TOMLPP)

add_library(sp_geometry STATIC app/geometry/mesh_data.cpp app/geometry/builtin_meshes.cpp
  app/geometry/tangent_space.cpp app/geometry/mesh_analysis.cpp)
target_link_libraries(sp_geometry PUBLIC sp_core glm::glm)

# Images made in code (checker, uv_grid, bricks, noise, the gradient sky).
add_library(sp_texture STATIC app/texture/procedural_textures.cpp)
target_link_libraries(sp_texture PUBLIC sp_core glm::glm)

add_library(sp_io STATIC
  app/io/glsl_include.cpp app/io/lesson_list.cpp app/io/model_loader.cpp app/io/model_import_sandbox.cpp app/io/mesh_source.cpp
  app/io/png_writer.cpp app/io/resource_paths.cpp app/io/file_watcher.cpp
  app/io/file_listing.cpp app/io/image_loader.cpp app/io/obj_reader.cpp app/io/load_progress.cpp)
target_link_libraries(sp_io PUBLIC sp_core sp_scene sp_geometry sp_texture Threads::Threads PRIVATE ${STB_LIBRARY} assimp::assimp
  PNG::PNG)
target_include_directories(sp_io PRIVATE ${STB_INCLUDE_DIR})
# Where the source tree's shaders/, presets/ and assets/ are, for a program run from the build tree:
# a file beside it (io/resource_paths.cpp), never a path compiled in, and never installed.
file(WRITE ${CMAKE_BINARY_DIR}/shader-playground-source "${CMAKE_CURRENT_SOURCE_DIR}\n")

add_library(sp_gl STATIC app/gl/gl_objects.cpp app/gl/shader_program.cpp)
target_link_libraries(sp_gl PUBLIC sp_io PkgConfig::EPOXY)

add_library(sp_render STATIC
  app/render/transforms.cpp app/render/gpu_mesh.cpp app/render/program_cache.cpp
  app/render/offscreen_target.cpp app/render/renderer.cpp app/render/gizmos.cpp app/render/split_frame.cpp app/render/texture_set.cpp app/render/skybox.cpp
  app/render/texture_previews.cpp app/render/raster_state.cpp app/render/renderer_probe.cpp)
target_link_libraries(sp_render PUBLIC sp_gl sp_scene sp_geometry sp_io sp_texture)

# Sanitizer builds check for leaks while the GL driver is loaded (leak_check.h).
add_library(sp_leak_check STATIC app/platform/leak_check.cpp)
target_include_directories(sp_leak_check PUBLIC app)

add_library(sp_platform STATIC app/platform/egl_context.cpp app/platform/allocator_tuning.cpp)
target_link_libraries(sp_platform PUBLIC sp_core PkgConfig::EPOXY PRIVATE sp_leak_check)

add_library(sp_platform_window STATIC app/platform/glfw_window.cpp)
target_link_libraries(sp_platform_window PUBLIC sp_core PkgConfig::EPOXY PRIVATE PkgConfig::GLFW sp_leak_check)

# Panels edit scene structs; the orbit camera is plain maths on CameraSettings.
add_library(sp_ui STATIC
  app/ui/orbit_camera.cpp app/ui/lighting_panels.cpp app/ui/scene_panels.cpp app/ui/tools_panels.cpp
  app/ui/texture_panels.cpp app/ui/objects_panel.cpp app/ui/schema_widgets.cpp
  app/ui/split_overlay.cpp app/ui/offscreen_imgui.cpp app/ui/inspector_panel.cpp app/ui/formula_text.cpp
  app/ui/ui_fonts.cpp)
target_link_libraries(sp_ui PUBLIC sp_scene sp_inspect glm::glm PkgConfig::IMGUI)

# The pixel inspector's formulas and evaluation: no GL (the probe itself is the renderer's).
add_library(sp_inspect STATIC app/inspect/formulas.cpp app/inspect/fragment_inspector.cpp)
target_include_directories(sp_inspect PUBLIC app)
target_link_libraries(sp_inspect PUBLIC sp_scene sp_render glm::glm)

# The headless tool's bookkeeping, without GL: comparing images, reports, which presets a batch renders.
add_library(sp_batch STATIC app/batch/image_compare.cpp app/batch/batch_report.cpp app/batch/json_value.cpp
  app/batch/json_text.cpp app/batch/job_list.cpp)
target_link_libraries(sp_batch PUBLIC sp_core sp_scene glm::glm PRIVATE sp_io)

add_library(sp_headless STATIC app/headless/headless_runner.cpp app/headless/mesh_info_json.cpp
  app/headless/inspection_json.cpp app/headless/preset_render.cpp
  app/headless/output_files.cpp app/headless/video_pipe.cpp app/headless/grader.cpp)
target_link_libraries(sp_headless PUBLIC sp_scene sp_inspect sp_batch PRIVATE sp_render sp_platform sp_io sp_ui)

add_library(sp_window STATIC app/window/window_app.cpp app/window/ui_layer.cpp app/window/inspector_tool.cpp
  app/window/magnifier.cpp app/window/preset_session.cpp app/window/key_commands.cpp app/window/renderer_views.cpp
  app/window/split_view.cpp app/window/window_panels.cpp app/window/mouse_input.cpp app/window/scene_sync.cpp
  app/window/live_reload.cpp app/window/frame_timing.cpp app/window/close_prompt.cpp
  app/window/window_settings.cpp app/window/ui_scale.cpp app/window/vertex_tool.cpp app/window/playback.cpp)
target_link_libraries(sp_window PUBLIC sp_scene PRIVATE sp_headless sp_render sp_platform_window sp_ui sp_io
  PkgConfig::IMGUI PkgConfig::GLFW PkgConfig::TOMLPP)

# The version and git revision, regenerated at every build (cmake/version_info.cmake).
add_custom_target(sp_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/version_info.cpp -P ${PROJECT_SOURCE_DIR}/cmake/version_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version_info.cpp)
add_library(sp_cli STATIC app/cli/command_line.cpp app/cli/option_suggestion.cpp
  ${CMAKE_BINARY_DIR}/generated/version_info.cpp)
add_dependencies(sp_cli sp_version_info)
target_link_libraries(sp_cli PUBLIC sp_core PRIVATE sp_headless sp_window sp_platform sp_scene CLI11::CLI11)

add_executable(playground app/main.cpp)
target_link_libraries(playground PRIVATE sp_cli sp_headless sp_window sp_platform sp_io)

# Installed as shader-playground: a bare `playground` in /usr/bin would clash. The build tree keeps
# its name. The data goes to PREFIX/share/shader-playground, where the program looks beside itself.
install(PROGRAMS $<TARGET_FILE:playground> DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME shader-playground)
# `cmake --install --strip` strips targets only; this copy is a program file, so strip it here.
install(CODE "if(CMAKE_INSTALL_DO_STRIP)
  execute_process(COMMAND ${CMAKE_STRIP} \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/shader-playground\")
endif()")
install(DIRECTORY shaders presets assets DESTINATION ${CMAKE_INSTALL_DATADIR}/shader-playground)
install(FILES packaging/shader-playground.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES packaging/shader-playground.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)
# The man page, made from --help and --version by Debian's help2man when it is there.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  # Run through a link named shader-playground: help2man names the page after the file it runs.
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/shader-playground.1
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:playground> ${CMAKE_BINARY_DIR}/man/shader-playground
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string ${PROJECT_VERSION}
            --name "a real-time rendering playground for learning the classic pipeline"
            --output ${CMAKE_BINARY_DIR}/shader-playground.1 ${CMAKE_BINARY_DIR}/man/shader-playground
    DEPENDS playground VERBATIM)
  add_custom_target(sp_man_page ALL DEPENDS ${CMAKE_BINARY_DIR}/shader-playground.1)
  install(FILES ${CMAKE_BINARY_DIR}/shader-playground.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (scripts/setup.sh installs it)")
endif()

# cpack -G DEB: a Debian package of the above, its dependencies found by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME shader-playground)
set(CPACK_PACKAGE_VENDOR "Shader Playground")
set(CPACK_PACKAGE_CONTACT "Shader Playground developers <shader-playground@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "A real-time rendering playground for learning the classic pipeline")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
# Loaded at run time (libepoxy opens EGL and GL; the UI font is a file), so dpkg-shlibdeps cannot see them.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl1, libgl1, libgl1-mesa-dri, fonts-dejavu-core")
set(CPACK_STRIP_FILES ON)
include(CPack)

option(SP_BUILD_TESTS "Build the tests" ON)
if(SP_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(SP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(SP_BUILD_BENCH "Build the benchmarks" OFF)
if(SP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
