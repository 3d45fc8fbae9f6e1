#include "window/window_settings.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/bounded_read.h"

namespace sp {

namespace fs = std::filesystem;

std::string configFolder() {
    fs::path dir;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) dir = xdg;
    else if (const char* home = std::getenv("HOME"); home && *home) dir = fs::path(home) / ".config";
    else return {};
    dir /= "shader-playground";
    std::error_code ec;
    fs::create_directories(dir, ec);
    return ec ? std::string() : dir.string();
}

RememberedWindow readRememberedWindow(const std::string& path, std::string* error) {
    RememberedWindow w;
    std::error_code ec;
    if (path.empty() || !fs::exists(path, ec)) return w;
    auto fail = [&](const std::string& what) {
        if (error) *error = what;
        return RememberedWindow{};
    };
    try {
        const std::string text = readRegularFile(path, 64 * 1024);  // a few lines; anything larger is not ours
        toml::table t = toml::parse(text, path);
        const toml::table* win = t["window"].as_table();
        if (!win) return w;
        // Each value within what a screen can hold; anything else is refused whole.
        auto integer = [&](const char* key, int lo, int hi) -> std::optional<int> {
            const toml::node* n = win->get(key);
            if (!n) return std::nullopt;
            auto v = n->value<int64_t>();
            if (!v || *v < lo || *v > hi)
                throw std::runtime_error(path + ":" + std::to_string(n->source().begin.line) + ": window." + key +
                                         " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
            return int(*v);
        };
        w.x = integer("x", -32768, 32767);
        w.y = integer("y", -32768, 32767);
        w.width = integer("width", 200, 16384).value_or(w.width);
        w.height = integer("height", 150, 16384).value_or(w.height);
        if (const toml::node* n = win->get("ui_scale")) {
            auto v = n->value<double>();
            if (!v || !std::isfinite(*v) || (*v != 0.0 && (*v < 0.5 || *v > 4.0)))
                throw std::runtime_error(path + ":" + std::to_string(n->source().begin.line) +
                                         ": window.ui_scale must be 0 or in [0.5, 4]");
            w.ui_scale = float(*v);
        }
        if (const toml::node* n = win->get("docked")) {
            auto v = n->value<bool>();
            if (!v) throw std::runtime_error(path + ":" + std::to_string(n->source().begin.line) + ": window.docked must be true or false");
            w.docked = *v;
        }
        if (const toml::node* n = win->get("last_preset")) {
            auto v = n->value<std::string>();
            if (!v || v->size() > 4096)
                throw std::runtime_error(path + ":" + std::to_string(n->source().begin.line) + ": window.last_preset must be a path");
            w.last_preset = *v;
        }
    } catch (const toml::parse_error& e) {
        std::ostringstream m;
        m << path << ":" << e.source().begin.line << ": " << e.description();
        return fail(m.str());
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    return w;
}

void writeRememberedWindow(const std::string& path, const RememberedWindow& w) {
    toml::table win;
    if (w.x) win.insert("x", *w.x);
    if (w.y) win.insert("y", *w.y);
    win.insert("width", w.width);
    win.insert("height", w.height);
    win.insert("ui_scale", double(w.ui_scale));
    if (w.docked) win.insert("docked", *w.docked);
    if (!w.last_preset.empty()) win.insert("last_preset", w.last_preset);
    toml::table t;
    t.insert("window", std::move(win));
    std::ostringstream out;
    out << "# Shader Playground remembers the window here (written on closing).\n" << t << "\n";
    writeFileAtomically(path, out.str());
}

}  // namespace sp
