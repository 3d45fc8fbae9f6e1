// Dear ImGui drawing into the bound framebuffer without a window: headless
// mode's labels (--split). Its own ImGui context and OpenGL 3 backend, made
// on the current GL context; the font is DejaVu Sans when installed
// (fonts-dejavu-core), else ImGui's own.
#pragma once

#include <functional>

struct ImDrawList;
struct ImGuiContext;
struct ImFont;

namespace sp {

class OffscreenImGui {
public:
    explicit OffscreenImGui(float font_size = 16.0f);
    ~OffscreenImGui();
    OffscreenImGui(const OffscreenImGui&) = delete;
    OffscreenImGui& operator=(const OffscreenImGui&) = delete;

    // One frame of `width` x `height` pixels: `paint` fills the foreground draw list, which is then
    // drawn over what the bound framebuffer holds.
    void draw(int width, int height, const std::function<void(ImDrawList*, ImFont*, float font_size)>& paint);

private:
    ImGuiContext* context_ = nullptr;
    ImGuiContext* previous_ = nullptr;
    ImFont* font_ = nullptr;
    float font_size_;
};

}  // namespace sp
