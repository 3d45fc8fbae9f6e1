// The window front end's frame loop, shaped as init / frame / shutdown: each window feature keeps its
// own state and code in its own file (window_state.h lists them), and this file only orders them.
#include "window/window_app.h"

#include "core/program_name.h"
#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "core/atomic_file.h"
#include "core/exit_codes.h"
#include "io/file_listing.h"
#include "io/image_loader.h"
#include "io/png_writer.h"
#include "platform/glfw_window.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"
#include "ui/panels.h"
#include "window/frame_timing.h"
#include "window/key_commands.h"
#include "window/live_reload.h"
#include "window/magnifier.h"
#include "window/mouse_input.h"
#include "window/preset_session.h"
#include "window/renderer_views.h"
#include "window/scene_sync.h"
#include "window/split_view.h"
#include "window/ui_layer.h"
#include "window/ui_scale.h"
#include "window/close_prompt.h"
#include "window/window_settings.h"
#include "window/window_panels.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

std::string timestampedName() {
    std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "playground-%Y%m%d-%H%M%S.png", std::localtime(&now));
    return buf;
}

class WindowApp {
public:
    WindowApp(const WindowAppOptions& opt, const ResourceDirs& dirs) : opt_(opt), dirs_(dirs) {}
    // Returns an exit code when the window cannot start, else -1.
    int init();
    // One frame: wait or poll, input, reloads, the panels, the 3D frame, the UI over it, the swap.
    void frame(uint64_t index);
    bool running() const { return !window_->shouldClose(); }
    void shutdown();
    int exitCode() const { return exit_code_; }

private:
    // init()'s steps; each returns an exit code when the window cannot start, else -1.
    int openFirstPreset();
    int openWindow();
    void initImGui();
    int initRenderer();
    void listPanelFiles();
    bool waitForWork(const LoadingStatus& loading);
    void handleInput(const InputEvents& input, const LoadingStatus& loading, bool& cancel_load);
    void drawPanels(const LoadingStatus& loading, bool& cancel_load);
    void drawScene(uint64_t index);
    void captureScreenshots(int fb_h);
    void handleClose();
    void remember();

    const WindowAppOptions& opt_;
    const ResourceDirs& dirs_;
    WindowState s_;
    std::string first_;           // the preset the window opened with
    std::string ini_;              // Dear ImGui's layout, in the config folder
    std::string settings_path_;    // window.toml beside it (window_settings.h)
    RememberedWindow remembered_;
    bool scale_from_ui_ = false;   // the View section chose the UI scale: remember it
    UiScale ui_scale_;
    ClosePrompt prompt_;
    std::vector<KeyPress> prompt_keys_;  // this frame's keys, while the prompt is open
    bool program_close_ = false;   // --frames ended the run: nothing to ask
    bool close_confirmed_ = false; // nothing unsaved, or the prompt's Save or Discard
    bool default_docked_ = false;  // what D toggles from when nothing is remembered
    std::unique_ptr<GlfwWindow> window_;
    std::unique_ptr<SharedUploadContext> upload_context_;  // outlives the renderer's loading threads
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<UiLayer> ui_layer_;  // panels change rarely; the layer re-renders them only when they do
    std::unique_ptr<OffscreenTarget> target_;  // with MSAA only
    std::unique_ptr<MouseInput> mouse_;
    std::unique_ptr<LiveReload> reload_;
    std::unique_ptr<FrameTiming> timing_;
    Magnifier magnifier_;
    SceneSync sync_;
    MouseFrame mouse_frame_;
    uint64_t settled_frames_ = 0;   // frames drawn with no load under way: what --frames counts
    bool screenshot_requested_ = false;
    bool waited_ = false;           // this frame began after a sleep
    double last_time_ = 0.0;
    bool loading_was_active_ = false;  // a model was loading when this frame began
    std::string loading_phase_;        // its phase then
    // Rendering on demand: when nothing moves (no input for a second, no program reading `time`, nothing to
    // reload), the loop sleeps until an event instead of drawing the same frame again. On llvmpipe every
    // frame is CPU time, and a saved shader is then drawn the moment its change is taken, not after a frame
    // in progress. --frames and --log-frame-times draw continuously, as they count frames.
    double active_until_ = 0.0;
    std::string title_;
    int exit_code_ = kExitOk;
    bool imgui_ = false;
};

int WindowApp::init() {
    s_.show_ui = !opt_.hide_ui;
    if (int code = openFirstPreset(); code >= 0) return code;
    if (int code = openWindow(); code >= 0) return code;
    initImGui();
    if (int code = initRenderer(); code >= 0) return code;
    listPanelFiles();
    reload_ = std::make_unique<LiveReload>(opt_.log_reload_timing);
    timing_ = std::make_unique<FrameTiming>(opt_.log_frame_times);
    mouse_ = std::make_unique<MouseInput>(*window_);
    last_time_ = window_->time();
    active_until_ = window_->time() + 1.0;
    return -1;
}

// What the window remembers, and the preset it opens: --preset, else the last one, else default.toml.
int WindowApp::openFirstPreset() {
    const std::string config = configFolder();
    if (!config.empty()) {
        ini_ = (fs::path(config) / "imgui.ini").string();
        settings_path_ = (fs::path(config) / "window.toml").string();
        std::string error;
        remembered_ = readRememberedWindow(settings_path_, &error);
        if (!error.empty()) std::cerr << programPrefix() << error << "; the window starts with its defaults\n";
    }
    first_ = opt_.preset;
    std::error_code exists_ec;
    if (first_.empty() && !remembered_.last_preset.empty() && fs::is_regular_file(remembered_.last_preset, exists_ec)) {
        first_ = remembered_.last_preset;
        std::cerr << programPrefix() << "opening the last preset, " << first_ << " (" << settings_path_ << ")\n";
    }
    if (first_.empty()) first_ = (fs::path(dirs_.presets) / "default.toml").string();
    if (!loadInto(s_, first_, opt_.overrides)) {
        std::cerr << s_.presets.message << "\n";
        return kExitBadInput;
    }
    // Saves killed half-way by an earlier run leave temporaries beside their targets.
    removeStaleTemporaries(presetDir(s_));
    if (fs::path(presetDir(s_)) != fs::path(dirs_.presets)) removeStaleTemporaries(dirs_.presets);
    if (!opt_.screenshot.empty()) {
        try {
            checkWritableTarget(opt_.screenshot);
        } catch (const WriteRefused& e) {
            std::cerr << programPrefix() << "--screenshot " << e.what() << "\n";
            return kExitBadInput;
        }
    }
    return -1;
}

int WindowApp::openWindow() {
    try {
        WindowOptions wo{remembered_.width, remembered_.height, "Shader Playground", opt_.vsync};
        if (remembered_.x && remembered_.y) {
            wo.place = true;
            wo.x = *remembered_.x;
            wo.y = *remembered_.y;
        }
        window_ = std::make_unique<GlfwWindow>(wo);
    } catch (const NoDisplayError& e) {
        std::cerr << programPrefix() << e.what() << "; to render without a window use --headless --preset FILE "
                  << "--out IMAGE.png\n";
        return kExitEnvironment;  // the machine lacks a display: nothing the user wrote is wrong
    } catch (const EnvironmentError& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return kExitEnvironment;
    }
    return -1;
}

// Dear ImGui over the window, at the UI scale: --ui-scale, else the remembered one, else the monitor's.
void WindowApp::initImGui() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    imgui_ = true;
    ImGui::GetIO().IniFilename = ini_.empty() ? nullptr : ini_.c_str();
    ImGui::StyleColorsDark();
    UiLayer::setOpaqueStyle(ImGui::GetStyle());
    ui_scale_.init();
    // --ui-scale for this run, else the scale chosen in the View section last time, else the monitor's.
    const float scale = opt_.ui_scale > 0.0f ? opt_.ui_scale
                        : remembered_.ui_scale > 0.0f ? remembered_.ui_scale : window_->contentScale();
    ui_scale_.apply(scale);
    s_.ui_scale = ui_scale_.scale();
    // Classroom mode docks the panels beside the view; D toggles, and the choice is remembered.
    default_docked_ = ui_scale_.scale() >= 1.5f;
    s_.docked = remembered_.docked.value_or(default_docked_);
    ImGui_ImplGlfw_InitForOpenGL(window_->handle(), true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    ui_scale_.backendReady();
}

// The renderer, with the window's loading threads, watchdog and UI layer.
int WindowApp::initRenderer() {
    // Model files are uploaded on their loading thread, through a context sharing the window's
    // (made before the renderer, so that it outlives the renderer's threads).
    upload_context_ = window_->createUploadContext();
    renderer_ = std::make_unique<Renderer>(ResourcePaths{dirs_.shaders, dirs_.assets}, opt_.model_limits);
    renderer_->setAnalyzeMeshes(true);  // the Stats panel's mesh inspector
    renderer_->setAsyncLoads(true);     // model files load off the frame loop
    if (upload_context_) renderer_->setUploadContext(upload_context_.get());
    else std::cerr << programPrefix() << "no shared GL context; large models upload in slices between frames\n";
    // A saved shader that loops forever must not replace the program drawing now, nor hold up the
    // frames while it is tried: its test frame is drawn on a thread, in a headless context of its own.
    renderer_->enableProgramTrials(
        2.0, makeWorkerContext, [] { glfwPostEmptyEvent(); });
    s_.live.renderer = window_->description();
    try {
        ui_layer_ = std::make_unique<UiLayer>(dirs_.shaders);
    } catch (const std::exception& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return kExitBadInput;
    }
    return -1;
}

// The presets, lessons, models, images and skyboxes the panels offer.
void WindowApp::listPanelFiles() {
    s_.presets.files = listFiles({dirs_.presets, presetDir(s_)}, {".toml"}, false);
    const std::string list = (fs::path(dirs_.presets) / "lessons.txt").string();
    std::error_code ec;
    if (fs::exists(list, ec)) {
        try {
            s_.lessons = readLessonList(list);
        } catch (const std::exception& e) {
            std::cerr << programPrefix() << e.what() << "\n";
        }
    }
    s_.mesh_files = listFiles({dirs_.assets}, {".obj", ".ply", ".stl", ".off", ".gltf", ".glb", ".fbx", ".dae", ".3ds"}, true);
    s_.textures.image_files = listFiles({dirs_.assets}, imageFileExtensions(), true);
    s_.textures.skybox_dirs = skyboxFolders(dirs_.assets);
}

// Sleeps until an event when nothing moves; returns whether it did.
bool WindowApp::waitForWork(const LoadingStatus& loading) {
    // While a model loads the loop keeps drawing (the progress bar moves), at most 30 times a
    // second: on 2 cores every frame llvmpipe draws is CPU the load does not get. Input wakes it.
    const bool playing = s_.scene.animation.duration > 0.0f && s_.playback.playing;
    const bool must_draw = opt_.frames > 0 || opt_.log_frame_times || playing || renderer_->animated();
    const bool continuous = must_draw || loading.active;
    const bool wait = !continuous && !s_.dirty && !s_.reload_all && window_->time() >= active_until_;
    const double load_pause = loading.active && !must_draw ? 1.0 / 30.0 - (window_->time() - last_time_) : 0.0;
    if (wait) window_->waitEvents(reload_->hasPending() ? 0.002 : 0.5);
    else if (load_pause > 0.0) window_->waitEvents(load_pause);
    else window_->pollEvents();
    return wait;
}

void WindowApp::handleInput(const InputEvents& input, const LoadingStatus& loading, bool& cancel_load) {
    ImGuiIO& io = ImGui::GetIO();
    mouse_frame_ = mouse_->update(s_, input, io.WantCaptureMouse);
    const int fb_w = s_.fb_w, fb_h = s_.fb_h;
    if (mouse_frame_.clicked && fb_w > 0 && fb_h > 0) {
        FrameInput view{s_.view_w, fb_h, window_->time(), 0};
        view.origin_x = s_.view_x;
        if (handleViewClick(s_, *renderer_, view)) ui_layer_->invalidate();
        active_until_ = window_->time() + 1.0;
    }
    // Esc while a model loads abandons the load (and closes the window otherwise).
    std::vector<KeyPress> keys = input.keys_pressed;
    if (loading.active) {
        for (auto it = keys.begin(); it != keys.end();) {
            if (it->key == GLFW_KEY_ESCAPE) {
                cancel_load = true;
                it = keys.erase(it);
            } else {
                ++it;
            }
        }
    }
    handleKeys(s_, keys, io.WantCaptureKeyboard, screenshot_requested_);
    if (s_.lesson_step != 0) {
        // PgDn / PgUp: the next or previous preset of presets/lessons.txt (the first from elsewhere).
        if (auto i = nextLesson(s_.lessons, s_.preset_path, s_.lesson_step)) {
            loadInto(s_, s_.lessons[*i].preset, opt_.overrides);
            std::cerr << "lesson " << (*i + 1) << " of " << s_.lessons.size() << ": " << s_.lessons[*i].preset << "\n";
        }
        s_.lesson_step = 0;
    }
    // Input keeps the loop drawing for a second: ImGui's hover, tooltips and text cursor need frames.
    if (!input.keys_pressed.empty() || input.scroll != 0.0 || mouse_frame_.dx || mouse_frame_.dy || io.WantTextInput ||
        window_->mouseButtonDown(GLFW_MOUSE_BUTTON_LEFT) || window_->mouseButtonDown(GLFW_MOUSE_BUTTON_RIGHT) ||
        window_->mouseButtonDown(GLFW_MOUSE_BUTTON_MIDDLE) || fb_w != s_.last_fb_w || fb_h != s_.last_fb_h)
        active_until_ = window_->time() + 1.0;
    s_.last_fb_w = fb_w;
    s_.last_fb_h = fb_h;
}

void WindowApp::drawPanels(const LoadingStatus& loading, bool& cancel_load) {
    updateCompare(s_);
    // The 3D view: the whole frame, unless the docked column takes the left of it.
    s_.view_x = 0;
    s_.view_w = s_.fb_w;
    if (s_.show_ui) drawUi(s_, opt_.overrides);
    if (s_.open_editor) {
        // E: the selected object's program, its fragment shader first.
        s_.editor.open(renderer_->programFiles(size_t(std::max(s_.selected, 0))));
        s_.open_editor = false;
    }
    if (s_.show_ui) s_.editor.draw(s_.shader_errors);
    if (s_.show_shortcuts) drawShortcutsWindow(&s_.show_shortcuts);
    if (s_.show_ui && s_.scene.animation.duration > 0.0f) {
        const float to_ui = 1.0f / std::max(s_.fb_scale, 1e-3f);  // framebuffer pixels to ImGui's units
        const bool seeked = drawTimeline(s_.playback, s_.scene.animation, (float(s_.view_x) + float(s_.view_w) * 0.5f) * to_ui,
                                         float(s_.fb_h) * to_ui, float(s_.view_w) * to_ui, ui_scale_.scale());
        if (seeked || s_.playback.playing) ui_layer_->invalidate();  // the frame counter moves
    }
    drawSplitOverlay(s_, s_.fb_w, s_.fb_h);
    switch (prompt_.draw(prompt_keys_)) {
        case ClosePrompt::Answer::Save:
            if (hasUnsavedPresetChanges(s_)) saveTo(s_, s_.preset_path);
            if (!s_.editor.saveAll()) {
                std::cerr << "the shader editor could not save " << s_.editor.unsavedFiles() << "\n";
                prompt_.ask(s_);
            } else if (s_.presets.message_is_error) {
                std::cerr << s_.presets.message << "\n";
                prompt_.ask(s_);  // not saved: ask again (the Presets panel says why)
            } else {
                close_confirmed_ = true;
                window_->requestClose();
            }
            break;
        case ClosePrompt::Answer::Discard:
            close_confirmed_ = true;
            window_->requestClose();
            break;
        case ClosePrompt::Answer::Cancel:
        case ClosePrompt::Answer::None: break;
    }
    if (prompt_.open()) ui_layer_->invalidate();
    if (loading.active) {
        LoadingView view{fs::path(loading.file).filename().string(), toString(loading.phase), loading.fraction,
                         loading.seconds, loading.loads};
        cancel_load |= drawLoadingOverlay(view);
        ui_layer_->invalidate();  // the bar moves every frame
    }
}

void WindowApp::captureScreenshots(int fb_h) {
    // The 3D frame without the UI.
    auto pixels = [&] {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        return readBoundRgb(s_.view_w, fb_h, s_.view_x, 0);
    };
    // --frames counts the frames of the scene as loaded, not those drawn while a model loads.
    if (!renderer_->loading().active) ++settled_frames_;
    const bool last = opt_.frames > 0 && settled_frames_ >= uint64_t(opt_.frames);
    if (screenshot_requested_) {
        std::string name = timestampedName();
        try {
            writePng(name, s_.view_w, fb_h, pixels());
            s_.presets.message = "screenshot " + name;
            s_.presets.message_is_error = false;
        } catch (const std::exception& e) {
            s_.presets.message = e.what();
            s_.presets.message_is_error = true;
        }
        screenshot_requested_ = false;
    }
    if (!opt_.screenshot.empty() && (last || window_->shouldClose())) {
        try {
            writePng(opt_.screenshot, s_.view_w, fb_h, pixels());
        } catch (const std::exception& e) {
            std::cerr << programPrefix() << e.what() << "\n";
            exit_code_ = kExitBadInput;
        }
    }
    if (last) {
        program_close_ = true;
        window_->requestClose();
    }
}

// Esc or the close button: closes at once when nothing is unsaved, else asks (close_prompt.h).
void WindowApp::handleClose() {
    const bool asked = s_.close_requested || (window_->shouldClose() && !program_close_ && !close_confirmed_);
    s_.close_requested = false;
    if (!asked) return;
    if (prompt_.open()) {
        window_->cancelClose();  // already asking
        return;
    }
    if (hasUnsavedChanges(s_)) {
        window_->cancelClose();
        prompt_.ask(s_);
        std::cerr << "unsaved changes to " << s_.preset_path << " (" << unsavedKeys(s_)
                  << "): save (S), discard (D) or cancel (Esc)?" << std::endl;
        active_until_ = window_->time() + 1.0;
    } else {
        close_confirmed_ = true;
        window_->requestClose();
    }
}

// On closing: the window's size and place, the UI scale chosen in the View section, docking, the preset.
void WindowApp::remember() {
    if (settings_path_.empty() || !window_) return;
    RememberedWindow w = remembered_;
    const WindowPlacement p = window_->placement();
    w.x = p.x;
    w.y = p.y;
    w.width = std::clamp(p.width, 200, 16384);
    w.height = std::clamp(p.height, 150, 16384);
    if (scale_from_ui_) w.ui_scale = ui_scale_.scale();
    if (remembered_.docked || s_.docked != default_docked_) w.docked = s_.docked;
    w.last_preset = s_.preset_path;
    try {
        writeRememberedWindow(settings_path_, w);
    } catch (const std::exception& e) {
        std::cerr << programPrefix() << e.what() << "\n";
    }
}

// The 3D frame. Without MSAA the renderer draws straight into the window: a blit from an offscreen target
// costs llvmpipe about 4 ms at 1280x720 (docs/performance.md). With MSAA it draws into the same
// multisampled OffscreenTarget as headless mode and resolves.
void WindowApp::drawScene(uint64_t index) {
    const int fb_w = s_.fb_w, fb_h = s_.fb_h;
    if (fb_w <= 0 || fb_h <= 0 || s_.view_w <= 0) return;
    const bool msaa = s_.scene.output.msaa >= 2;
    if (!msaa) target_.reset();
    else if (!target_ || target_->width() != fb_w || target_->height() != fb_h)
        target_ = std::make_unique<OffscreenTarget>(fb_w, fb_h, s_.scene.output.msaa);
    const double now = window_->time();
    if (target_) target_->bind();
    else glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // [animation]: the scene at the playback clock's time; the time uniform follows the same clock.
    s_.playback.advance(s_.scene.animation, now);
    // The view's frame: the docked column is not drawn under (its pixels are the panels').
    FrameInput frame{s_.view_w, fb_h, shaderTime(s_.scene.animation, s_.playback.t), index};
    frame.origin_x = s_.view_x;
    // The selection is outlined only while the UI is shown: a screenshot is the scene alone.
    frame.selected_object = s_.show_ui && s_.outline && opt_.screenshot.empty() ? s_.selected : -1;
    updateCompare(s_);
    updateShownScenes(s_, s_.playback.t, frame);
    const Scene& scene = viewScene(s_);
    if (!s_.shown_right) renderer_->draw(scene, frame);
    else drawSplit(*renderer_, scene, *s_.shown_right, presetDir(s_), splitLayout(s_.scene.compare, frame));
    s_.live.draw_calls = renderer_->drawCalls();
    if (target_) target_->present(0);
    const bool probed = s_.right ? updateSplitInspector(*renderer_, s_, frame) : s_.inspector.update(*renderer_, scene, frame);
    if (probed) ui_layer_->invalidate();
    if (s_.vertex.update(scene, s_.view_w, fb_h)) ui_layer_->invalidate();
    captureScreenshots(fb_h);
    // The magnifier, after the screenshots (they are the 3D frame alone), before the panels.
    if (s_.scene.debug.magnify >= 2) {
        magnifier_.draw(fb_w, fb_h, int(mouse_frame_.x * s_.fb_scale), fb_h - 1 - int(mouse_frame_.y * s_.fb_scale),
                        s_.scene.debug.magnify);
        active_until_ = window_->time() + 1.0;  // it follows the cursor
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w, fb_h);
    // A frame after a sleep says how long the sleep was, not what a frame costs.
    const double ms = (now - last_time_) * 1000.0;
    if (index > 0 && !waited_) s_.live.frame_ms.push_back(float(ms));
    const LoadingStatus after = renderer_->loading();
    timing_->frameDrawn(loading_was_active_, after.active, index > 0 && !waited_, ms, loading_phase_);
    last_time_ = now;
    while (s_.live.frame_ms.size() > 300) s_.live.frame_ms.pop_front();
    // A display a person can read, and one that lets the UI layer keep its cache between updates.
    if (now - s_.stats_shown_at >= 0.25 || s_.live.program != s_.stats.program) {
        s_.stats = s_.live;
        s_.stats_shown_at = now;
    }
}

void WindowApp::frame(uint64_t index) {
    const LoadingStatus loading = renderer_->loading();
    loading_was_active_ = loading.active;
    loading_phase_ = toString(loading.phase);
    waited_ = waitForWork(loading);
    InputEvents input = window_->takeInput();
    // Live reload, first thing after waking: what changed on disk since the last frame, settled.
    reload_->take(s_, *renderer_, opt_.overrides);
    // While the unsaved-changes prompt is open, the keys are its answers.
    prompt_keys_.clear();
    if (prompt_.open()) std::swap(prompt_keys_, input.keys_pressed);
    bool cancel_load = false;
    handleInput(input, loading, cancel_load);
    handleClose();
    // The View section's UI scale, between frames: the font atlas is built again at that size.
    if (std::fabs(s_.ui_scale - ui_scale_.scale()) > 0.01f && ui_scale_.apply(s_.ui_scale)) {
        scale_from_ui_ = true;
        ui_layer_->invalidate();
    }
    s_.ui_scale = ui_scale_.scale();

    if (refreshMipChain(s_, *renderer_)) ui_layer_->invalidate();
    ImGui_ImplOpenGL3_NewFrame();
    if (index == 0) UiLayer::sampleFontNearest();  // the font texture exists from here
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawPanels(loading, cancel_load);
    if (cancel_load) {
        renderer_->cancelLoads();
        // The objects keep the meshes they draw, and the scene says so again.
        for (size_t i = 0; i < s_.scene.objects.size(); ++i)
            if (auto drawn = renderer_->drawnMesh(i); drawn && *drawn != s_.scene.objects[i].mesh) {
                s_.scene.objects[i].mesh = *drawn;
                s_.dirty = true;
            }
        std::cerr << "loading cancelled: " << loading.file << "\n";
    }
    // A background load finished (or failed): the next prepare() puts it to use.
    if (renderer_->pollLoads()) s_.dirty = true;
    // A new program's trial ended: it draws from now on, or its rejection is shown.
    if (renderer_->settleProgramTrials()) s_.dirty = true;
    if (s_.reload_all) {
        renderer_->reloadAll();
        s_.reload_all = false;
        s_.dirty = true;
        std::cerr << "reload: everything (F5)\n";
    }
    if (s_.dirty) {
        if (sync_.prepare(s_, *renderer_)) ui_layer_->invalidate();
        reload_->prepared(s_, *renderer_);
    }
    std::string want_title = "Shader Playground - " + (s_.scene.title.empty() ? first_ : s_.scene.title);
    if (want_title != title_) window_->setTitle(title_ = want_title);

    drawScene(index);
    ImGui::Render();
    ui_layer_->draw(ImGui::GetDrawData(), s_.fb_w, s_.fb_h);
    window_->swapBuffers();
    timing_->swapped(index);
    reload_->presented(*renderer_);
}

void WindowApp::shutdown() {
    if (timing_) timing_->report();
    // How often the panels were drawn again, for bench/window_bench.sh (the rest of the frames only copied them).
    if (opt_.log_frame_times && ui_layer_) std::cout << "ui-layer-rerenders: " << ui_layer_->rerenders() << std::endl;
    remember();
    // GL objects go while the context is current; the upload context after the renderer's threads.
    target_.reset();
    ui_layer_.reset();
    renderer_.reset();
    upload_context_.reset();
    if (imgui_) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        imgui_ = false;
    }
}

}  // namespace

int runWindow(const WindowAppOptions& opt, const ResourceDirs& dirs) {
    WindowApp app(opt, dirs);
    if (int code = app.init(); code >= 0) {
        app.shutdown();
        return code;
    }
    for (uint64_t frame = 0; app.running(); ++frame) app.frame(frame);
    app.shutdown();
    return app.exitCode();
}

}  // namespace sp
