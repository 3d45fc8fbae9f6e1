# inspect: the course's formulas on the CPU and the pixel inspector's evaluation of a probed fragment.
# No GL call; it reads the probe's sample type (render/probe_sample.h).
add_library(sp_inspect STATIC formulas.cpp fragment_inspector.cpp)
target_link_libraries(sp_inspect PUBLIC sp_scene sp_geometry sp_render glm::glm)
