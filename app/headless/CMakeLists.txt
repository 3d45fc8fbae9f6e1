# headless: the front end without a display (EGL): renders, comparisons, reports, grading, video.
add_library(sp_headless STATIC headless_runner.cpp mesh_info_json.cpp inspection_json.cpp preset_render.cpp
  output_files.cpp video_pipe.cpp grader.cpp grade_rubric.cpp grade_submission.cpp run_inputs.cpp report_merge.cpp
  lesson_doc.cpp)
target_link_libraries(sp_headless PUBLIC sp_scene sp_inspect sp_batch PRIVATE sp_render sp_platform sp_io sp_ui
  PkgConfig::TOMLPP)
