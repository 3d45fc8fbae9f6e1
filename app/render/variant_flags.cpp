#include "render/variant_flags.h"

#include "scene/schema.h"

namespace sp {

namespace {

using Show = VariantFlagRow::Show;
using F = VariantFlags;

const schema::Schema& S() { return schema::presetSchema(); }

}  // namespace

const std::vector<VariantFlagRow>& variantFlagTable() {
    // In the order the variant's name lists them.
    static const std::vector<VariantFlagRow> rows = {
        {"NUM_LIGHTS", "lights", Show::LabelAndValue, [](const F& f) { return f.num_lights; }},
        {"USE_VERTEX_COLOR", "vertex colour", Show::Label, [](const F& f) { return int(f.vertex_color); }},
        {"TOON_LEVELS", "toon", Show::LabelAndValue, [](const F& f) { return f.toon_levels; }},
        {"TOON_TARGET", "toon target", Show::LabelAndName, [](const F& f) { return int(f.toon_target); },
         [](int v) { return S().toon_targets.nameOf(v); }, [](int v) { return S().toon_targets.defines(v); }},
        {"FOG_ENABLED", "fog", Show::Label, [](const F& f) { return int(f.fog); }},
        {"DEBUG_VIEW", "debug", Show::LabelAndName, [](const F& f) { return int(f.debug); },
         [](int v) { return S().debug_views.nameOf(v); }, [](int v) { return S().debug_views.defines(v); }},
        {"DEBUG_LIGHT", "", Show::Never, [](const F& f) { return f.debug_light; }},
        {"HAS_DIFFUSE_MAP", "diffuse map", Show::Label, [](const F& f) { return int(f.diffuse_map); }},
        {"HAS_SPECULAR_MAP", "specular map", Show::Label, [](const F& f) { return int(f.specular_map); }},
        {"NORMAL_MAPPING", "normal map", Show::Label, [](const F& f) { return int(f.normal_mapping); }},
        {"PARALLAX_MODE", "parallax", Show::LabelAndName, [](const F& f) { return int(f.parallax); },
         [](int v) { return S().parallax_modes.nameOf(v); }, [](int v) { return S().parallax_modes.defines(v); }},
        {"ENVIRONMENT", "environment", Show::Label, [](const F& f) { return f.environment; }, nullptr, nullptr,
         [] { return std::vector<std::string>{"#define ENVIRONMENT_NONE 0", "#define ENVIRONMENT_BACKGROUND 1",
                                              "#define ENVIRONMENT_SKYBOX 2"}; }},
        {"INSTANCED", "instanced", Show::Label, [](const F& f) { return int(f.instanced); }},
        {"SHOW_BACKFACES", "back faces", Show::Label, [](const F& f) { return int(f.show_backfaces); }},
        {"PROBE", "probe", Show::LabelAndValue, [](const F& f) { return f.probe; }},
    };
    return rows;
}

std::vector<std::string> flagDefines(const VariantFlags& f) {
    std::vector<std::string> d;
    for (const VariantFlagRow& r : variantFlagTable()) {
        if (r.constants)
            for (std::string& c : r.constants()) d.push_back(std::move(c));
        if (r.enum_defines) {
            for (std::string& e : r.enum_defines(r.value(f))) d.push_back(std::move(e));
        } else {
            d.push_back(std::string("#define ") + r.define + " " + std::to_string(r.value(f)));
        }
    }
    // The wrap modes are a uniform (texture_wrap), compared with their names.
    for (const auto& [name, value] : S().wrap_modes.values)
        d.push_back("#define " + S().wrap_modes.defineOf(value) + " " + std::to_string(value));
    return d;
}

std::string flagNames(const VariantFlags& f) {
    std::string n;
    for (const VariantFlagRow& r : variantFlagTable()) {
        const int v = r.value(f);
        const bool always = &r == &variantFlagTable().front();  // "lights 0" is worth saying too
        if (r.show == Show::Never || (v == 0 && !always)) continue;
        n += n.empty() ? "" : ", ";
        n += r.label;
        if (r.show == Show::LabelAndValue) n += " " + std::to_string(v);
        if (r.show == Show::LabelAndName) n += std::string(" ") + r.name_of(v);
    }
    return n;
}

}  // namespace sp
