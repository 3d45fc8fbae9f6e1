// Fuzz target: the preset reader, with --set overrides.
// Input: TOML text; after a line "--set", each line is one KEY=VALUE override.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/preset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    std::vector<sp::Override> overrides;
    const size_t marker = text.find("\n--set\n");
    if (marker != std::string::npos) {
        std::string rest = text.substr(marker + 7);
        text.resize(marker + 1);
        size_t at = 0;
        while (at < rest.size() && overrides.size() < 16) {
            size_t nl = rest.find('\n', at);
            std::string line = rest.substr(at, nl == std::string::npos ? std::string::npos : nl - at);
            at = nl == std::string::npos ? rest.size() : nl + 1;
            try {
                overrides.push_back(sp::parseOverride(line));
            } catch (const sp::PresetError&) {
            }
        }
    }
    try {
        sp::PresetLocations where;
        sp::Scene scene = sp::loadPresetFromString(text, "fuzz.toml", overrides, &where);
        // What loads must save and load back equal: the writer only emits what the reader accepts.
        const std::string saved = sp::savePresetToString(scene);
        if (!(sp::loadPresetFromString(saved, "saved.toml") == scene)) __builtin_trap();
    } catch (const sp::PresetError&) {
    }
    return 0;
}
