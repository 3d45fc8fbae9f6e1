# batch: the headless tool's bookkeeping without GL: image comparison, reports, which presets a batch renders.
add_library(sp_batch STATIC image_compare.cpp batch_report.cpp json.cpp job_list.cpp)
target_link_libraries(sp_batch PUBLIC sp_core sp_scene glm::glm nlohmann_json::nlohmann_json PRIVATE sp_io)
