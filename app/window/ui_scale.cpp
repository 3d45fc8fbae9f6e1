#include "window/ui_scale.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <backends/imgui_impl_opengl3.h>

#include "ui/ui_fonts.h"
#include "window/ui_layer.h"

namespace sp {

void UiScale::init() { base_ = ImGui::GetStyle(); }

bool UiScale::apply(float scale) {
    scale = std::clamp(scale, 0.5f, 4.0f);
    if (std::fabs(scale - scale_) < 0.01f) return false;
    scale_ = scale;
    ImGui::GetStyle() = base_;
    const bool dejavu = buildUiFonts(scale);
    if (std::fabs(scale - 1.0f) > 0.01f) {
        ImGui::GetStyle().ScaleAllSizes(scale);
        std::cerr << "ui scale " << scale;
        if (dejavu) std::cerr << " (DejaVu Sans " << std::round(14.0f * scale) << " px)";
        std::cerr << "\n";
    }
    if (backend_ready_) {
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
        UiLayer::sampleFontNearest();
    }
    return true;
}

}  // namespace sp
