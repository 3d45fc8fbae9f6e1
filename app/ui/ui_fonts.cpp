#include "ui/ui_fonts.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <imgui.h>

namespace sp {

bool buildUiFonts(float scale) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    io.FontGlobalScale = 1.0f;
    std::error_code ec;
    const bool dejavu = std::filesystem::is_regular_file(kDejaVuSans, ec);
    // Latin-1 (with the centred dot), Greek, super- and subscripts, mathematical operators.
    static const ImWchar all[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2070, 0x209F, 0x2200, 0x22FF, 0};
    static const ImWchar formula[] = {0x00B7, 0x00B7, 0x00B2, 0x00B3, 0x0370, 0x03FF, 0x2070, 0x209F, 0x2200, 0x22FF, 0};
    if (std::fabs(scale - 1.0f) <= 0.01f) {
        io.Fonts->AddFontDefault();
        if (dejavu) {
            // Merged: ImGui's glyphs for ASCII (the layout the window tests know), DejaVu's for the rest.
            ImFontConfig merge;
            merge.MergeMode = true;
            io.Fonts->AddFontFromFileTTF(kDejaVuSans, 13.0f, &merge, formula);
        }
    } else if (dejavu) {
        io.Fonts->AddFontFromFileTTF(kDejaVuSans, std::round(14.0f * scale), nullptr, all);
    } else {
        io.Fonts->AddFontDefault();
        io.FontGlobalScale = scale;  // blurred, but readable
    }
    // The formulas' sub- and superscripts: DejaVu at 70% of the text's size, drawn at its own size (a
    // bitmap font scaled down is a blur). Fonts[1]; formula_text.cpp falls back to scaling without it.
    if (dejavu) {
        const float text = std::fabs(scale - 1.0f) <= 0.01f ? 13.0f : std::round(14.0f * scale);
        io.Fonts->AddFontFromFileTTF(kDejaVuSans, std::max(8.0f, std::round(0.7f * text + 1.0f)), nullptr, all);
    }
    return dejavu;
}

ImFont* scriptFont() {
    ImGuiIO& io = ImGui::GetIO();
    return io.Fonts->Fonts.Size > 1 ? io.Fonts->Fonts[1] : nullptr;
}

}  // namespace sp
