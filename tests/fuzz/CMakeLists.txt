# Fuzz targets (issue #9). Each fuzz_X.cpp defines LLVMFuzzerTestOneInput.
# - With SP_FUZZ=ON (clang; scripts/fuzz.sh makes that build): fuzz_X, a
#   libFuzzer binary with ASan and UBSan.
# - Otherwise: fuzz_replay_X, the same target fed every file of its corpus
#   once by replay_main.cpp, a CTest test (fast, no fuzzing), so each finding
#   committed under corpus/X/ stays a regression test.
set(SP_FUZZ_TARGETS preset glsl compiler_log image model)
set(SP_FUZZ_LIBS_preset sp_scene)
set(SP_FUZZ_LIBS_glsl sp_io sp_render)
set(SP_FUZZ_LIBS_compiler_log sp_gl)
set(SP_FUZZ_LIBS_image sp_io)
set(SP_FUZZ_LIBS_model sp_io)
# Seeds replayed beside the corpus: the shipped presets and shaders.
set(SP_FUZZ_SEEDS_preset ${PROJECT_SOURCE_DIR}/presets)
set(SP_FUZZ_SEEDS_glsl ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/presets/custom)

foreach(t IN LISTS SP_FUZZ_TARGETS)
  if(SP_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE ${SP_FUZZ_LIBS_${t}})
  else()
    add_executable(fuzz_replay_${t} fuzz_${t}.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${t} PRIVATE ${SP_FUZZ_LIBS_${t}})
    add_test(NAME fuzz_replay_${t}
      COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${SP_FUZZ_SEEDS_${t}})
    set_tests_properties(fuzz_replay_${t} PROPERTIES TIMEOUT 600)
  endif()
endforeach()
# assimp leaks on some broken files (RAW among the seeds): not the program's leak, since each import
# runs in a child process that exits (io/model_import_sandbox.cpp). Replayed in process here, the
# model corpus is checked by ASan and UBSan but not for leaks.
# The others (no GL context) are checked for leaks in the sanitizer run (scripts/test.sh turns
# LeakSanitizer on per test: docs/reliability.md).
if(SP_SANITIZE AND NOT SP_FUZZ)
  set_tests_properties(fuzz_replay_preset fuzz_replay_glsl fuzz_replay_compiler_log fuzz_replay_image PROPERTIES
    ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=1")
endif()
