// For preset tests: the PresetError a preset text raises (a test failure when none).
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene/preset.h"

namespace sp {

inline PresetError errorOf(const std::string& text, const std::vector<Override>& ov = {},
                           const std::string& file = "p.toml") {
    try {
        loadPresetFromString(text, file, ov);
    } catch (const PresetError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return PresetError("", 0, 0, "", "", false);
}

}  // namespace sp
