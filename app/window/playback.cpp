#include "window/playback.h"

#include <cmath>
#include <cstdio>

#include <imgui.h>

namespace sp {

namespace {
double wrap(const AnimationSettings& a, double t) {
    if (a.duration <= 0.0f) return std::max(0.0, t);
    const double d = double(a.duration);
    t = std::fmod(t, d);
    return t < 0.0 ? t + d : t;
}
}  // namespace

long long Playback::frame(const AnimationSettings& a) const { return std::llround(t * double(a.fps)); }

void Playback::advance(const AnimationSettings& a, double now) {
    if (last >= 0.0 && playing) t = wrap(a, t + (now - last));
    last = now;
}

void Playback::step(const AnimationSettings& a, int step) {
    playing = false;
    t = wrap(a, double(frame(a) + step) / double(a.fps));
}

void Playback::seek(const AnimationSettings& a, double seconds) { t = wrap(a, seconds); }

bool drawTimeline(Playback& p, const AnimationSettings& a, float centre_x, float bottom, float width, float scale) {
    ImGui::SetNextWindowPos(ImVec2(centre_x, bottom - 8.0f * scale), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(std::min(width - 20.0f * scale, 640.0f * scale), 0.0f), ImGuiCond_Always);
    bool changed = false;
    if (ImGui::Begin("Timeline", nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing)) {
        if (ImGui::Button(p.playing ? "Pause" : "Play")) p.playing = !p.playing;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space; , and . step one frame");
        ImGui::SameLine();
        const int frames = std::max(1, int(std::lround(double(a.duration) * double(a.fps))));
        char label[64];
        std::snprintf(label, sizeof label, "frame %lld / %d", p.frame(a) % frames, frames);
        ImGui::TextUnformatted(label);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(-1.0f);
        float t = float(p.t);
        if (ImGui::SliderFloat("##time", &t, 0.0f, a.duration, "t = %.2f s")) {
            p.seek(a, double(t));
            p.playing = false;
            changed = true;
        }
    }
    ImGui::End();
    return changed;
}

}  // namespace sp
