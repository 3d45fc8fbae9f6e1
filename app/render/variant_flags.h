// What a program variant is specialized for beyond its kind and files: one #define each. The same
// struct is the variant's (render/program_cache.h's ProgramVariant derives from it) and the pixel
// inspector's record of what drew a fragment (render/probe_sample.h's ProbeProgram), so the probe's
// twin is a copy, not a field-by-field list. One table (variantFlagTable) drives the #defines, the
// variant's name and its cache key: a new flag is a field here and a row there.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace sp {

struct VariantFlags {
    int num_lights = 1;
    bool vertex_color = false;
    int toon_levels = 0;
    ToonTarget toon_target = ToonTarget::Color;
    bool fog = false;
    DebugView debug = DebugView::Shaded;
    int debug_light = -1;     // a light_N view: light N's index among the enabled lights; -1 none
    bool diffuse_map = false;
    bool specular_map = false;
    bool normal_mapping = false;
    ParallaxMode parallax = ParallaxMode::Off;
    int environment = 0;      // 0 none, 1 background colour, 2 skybox
    bool instanced = false;   // [objects.instances]: offsets from gl_InstanceID
    bool show_backfaces = false;  // [debug] show_backfaces: back faces in backface_color (surface.glsl's faceColor)
    int probe = 0;            // the pixel inspector's passes 1 and 2 (shaders/probe.glsl); 0 in every frame
};

// One flag: its #define, how the variant's name shows it, and its value.
struct VariantFlagRow {
    const char* define;  // "FOG_ENABLED"; for an enum of the schema, the EnumSpec's define ("DEBUG_VIEW")
    const char* label;   // in name(): ", fog" while the value is not 0; "" never shown
    enum class Show { Never, Label, LabelAndValue, LabelAndName } show;
    int (*value)(const VariantFlags&);
    // An enum of the schema (debug view, parallax mode, toon target): its names and defines.
    const char* (*name_of)(int value) = nullptr;
    std::vector<std::string> (*enum_defines)(int value) = nullptr;
    std::vector<std::string> (*constants)() = nullptr;  // further #defines the GLSL compares with
};

const std::vector<VariantFlagRow>& variantFlagTable();

// "#define NUM_LIGHTS 2", ...; enums by the schema's names: "#define DEBUG_VIEW_UV 3" ... "#define DEBUG_VIEW DEBUG_VIEW_UV".
std::vector<std::string> flagDefines(const VariantFlags& f);
// ", vertex colour, toon 3, fog, debug uv": the flags that are on, for labels and messages.
std::string flagNames(const VariantFlags& f);

}  // namespace sp
