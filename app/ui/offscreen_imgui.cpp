#include "ui/offscreen_imgui.h"

#include <filesystem>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace sp {

namespace {
constexpr const char* kDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

OffscreenImGui::OffscreenImGui(float font_size) : font_size_(font_size) {
    previous_ = ImGui::GetCurrentContext();
    context_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(context_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // nothing of a headless run is remembered
    io.LogFilename = nullptr;
    std::error_code ec;
    if (std::filesystem::is_regular_file(kDejaVuSans, ec)) font_ = io.Fonts->AddFontFromFileTTF(kDejaVuSans, font_size);
    if (!font_) font_ = io.Fonts->AddFontDefault();
    ImGui_ImplOpenGL3_Init("#version 330 core");
    ImGui::SetCurrentContext(previous_);
}

OffscreenImGui::~OffscreenImGui() {
    ImGui::SetCurrentContext(context_);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous_);
}

void OffscreenImGui::draw(int width, int height, const std::function<void(ImDrawList*, ImFont*, float)>& paint) {
    ImGui::SetCurrentContext(context_);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DeltaTime = 1.0f / 60.0f;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    paint(ImGui::GetForegroundDrawList(), font_, font_size_);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ImGui::SetCurrentContext(previous_);
}

}  // namespace sp
