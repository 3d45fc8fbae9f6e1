find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers shared by the tests that run the real binary.
add_library(sp_test_support STATIC support/test_support.cpp)
target_link_libraries(sp_test_support PUBLIC GTest::gtest glm::glm PRIVATE ${STB_LIBRARY})
target_include_directories(sp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support ${STB_INCLUDE_DIR})
target_compile_definitions(sp_test_support PRIVATE
  PLAYGROUND_BIN="$<TARGET_FILE:playground>"
  SP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
add_dependencies(sp_test_support playground)

# Unit tests: no GL; the binary only as the model importer's spawned child (hardening_test.cpp).
add_executable(unit_tests
  unit/preset_test.cpp unit/transforms_test.cpp unit/builtin_meshes_test.cpp unit/glsl_include_test.cpp unit/orbit_camera_test.cpp
  unit/file_watcher_test.cpp unit/texture_preset_test.cpp unit/tangent_space_test.cpp unit/procedural_textures_test.cpp
  unit/hardening_test.cpp unit/scene_schema_test.cpp unit/obj_reader_test.cpp unit/lesson_list_test.cpp
  unit/formula_text_test.cpp unit/gizmos_test.cpp unit/batch_tools_test.cpp unit/layering_test.cpp unit/subprocess_test.cpp
  unit/uniform_table_test.cpp unit/panel_keys_test.cpp unit/run_mode_test.cpp unit/function_length_test.cpp
  unit/sandbox_files_test.cpp unit/preset_merge_test.cpp unit/png_reader_test.cpp unit/model_readers_test.cpp unit/scene_memory_test.cpp)
target_link_libraries(unit_tests PRIVATE sp_scene sp_geometry sp_io sp_texture sp_render sp_ui sp_batch sp_headless sp_cli
  GTest::gtest_main)
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${STB_INCLUDE_DIR})
add_dependencies(unit_tests playground)
target_compile_definitions(unit_tests PRIVATE SP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PLAYGROUND_BIN="$<TARGET_FILE:playground>"
  SP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
# In the sanitizer run (scripts/test.sh) LeakSanitizer is on for the tests without a GL context
# only: docs/reliability.md, "Sanitizers", says why.
if(SP_SANITIZE)
  gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=1")
else()
  gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)
endif()

# docs/presets.md holds the output of --print-preset-reference (the key tables come from the schema).
add_test(NAME preset_reference_matches_docs
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_preset_reference.sh $<TARGET_FILE:playground> ${PROJECT_SOURCE_DIR}/docs/presets.md)

# The installed program and the Debian package (tests/install/check_install.sh). Not in the sanitizer
# build: nobody installs that one, and ASan writes each module's source path into its globals' metadata.
if(NOT SP_SANITIZE)
  add_test(NAME install_and_package
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_and_package PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# Tests of the headless program: pixels against the formulas, exit codes, messages.
add_executable(headless_tests
  headless/shading_test.cpp headless/cli_test.cpp headless/models_test.cpp headless/presets_test.cpp headless/custom_shader_test.cpp headless/texture_test.cpp
  headless/hostile_input_test.cpp headless/objects_test.cpp headless/lesson_presets_test.cpp headless/model_materials_test.cpp headless/mesh_info_test.cpp
  headless/import_breadth_test.cpp headless/inspector_test.cpp headless/split_test.cpp headless/gizmo_test.cpp
  headless/test_tool_test.cpp headless/grade_test.cpp headless/outputs_test.cpp headless/memory_budget_test.cpp)
target_link_libraries(headless_tests PRIVATE sp_test_support sp_render sp_texture sp_batch ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(headless_tests PRIVATE SP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(headless_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The real window under a private Xvfb, driven with xdotool and photographed with import.
add_executable(window_tests window/window_test.cpp window/live_reload_test.cpp window/texture_window_test.cpp
  window/model_loading_test.cpp window/desktop_behaviour_test.cpp
  window/window_driver.cpp)
target_link_libraries(window_tests PRIVATE sp_test_support GTest::gtest_main)
target_include_directories(window_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/window)
# One CTest test for the binary: all of it needs the one X server the script starts.
add_test(NAME window_tests
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/with_xvfb.sh $<TARGET_FILE:window_tests>)
set_tests_properties(window_tests PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# The renderer against a real (EGL) context: sharing between objects, reload, picking.
add_executable(render_tests headless/render_objects_test.cpp headless/program_trial_test.cpp)
target_link_libraries(render_tests PRIVATE sp_render sp_platform GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE SP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT "DISPLAY=")

# Every fuzz target's corpus, replayed once (tests/fuzz).
add_subdirectory(fuzz)

# 1,000 program rebuilds against a real (EGL) context: memory and GL objects stay flat.
add_executable(reload_soak_tests headless/reload_soak_test.cpp)
target_link_libraries(reload_soak_tests PRIVATE sp_render sp_platform GTest::gtest_main)
target_compile_definitions(reload_soak_tests PRIVATE SP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(reload_soak_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "DISPLAY=")

# Under ASan the soak tests' bound on RSS growth would measure ASan's quarantine
# (freed blocks held back, 256 MiB by default, to catch use after free), not
# the program: those two tests run with quarantine_size_mb=0, every other test
# with the quarantine on.
if(SP_SANITIZE)
  set_tests_properties(window_tests PROPERTIES
    ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::quarantine_size_mb=0")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_soak.cmake)
endif()
