# platform: what makes a GL context current (EGL headless, a GLFW window); nothing of shading.
# Sanitizer builds check for leaks while the GL driver is loaded (leak_check.h).
add_library(sp_leak_check STATIC leak_check.cpp)
target_link_libraries(sp_leak_check PUBLIC sp_core)

add_library(sp_platform STATIC egl_context.cpp allocator_tuning.cpp)
target_link_libraries(sp_platform PUBLIC sp_core PkgConfig::EPOXY PRIVATE sp_leak_check)

add_library(sp_platform_window STATIC glfw_window.cpp)
target_link_libraries(sp_platform_window PUBLIC sp_core PkgConfig::EPOXY PRIVATE PkgConfig::GLFW sp_leak_check)
