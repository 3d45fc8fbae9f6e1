// The one preset schema: shipped presets and 1,000 random scenes round-trip
// through the writer and reader equal; [[objects]], their overrides and
// instances; --set addressing of objects; the errors of each.
#include <algorithm>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "preset_errors.h"
#include "scene/preset.h"
#include "scene/schema.h"

namespace sp {
namespace {

namespace fs = std::filesystem;
using schema::KeySpec;
using schema::KeyType;
using schema::SectionSpec;

// A seeded generator of valid scenes over the schema: every key of every
// section gets a random value of its type within its range; a section whose
// values break one of its rules (far <= near) is reset to its defaults.
class SceneGenerator {
public:
    explicit SceneGenerator(uint32_t seed) : rng_(seed) {}

    Scene next() {
        const schema::Schema& S = schema::presetSchema();
        Scene s;
        fill(S.top, &s);
        for (const schema::SceneTable& t : S.scene_tables) fill(*t.spec, t.in(s));
        s.lights.resize(size_t(pick(0, kMaxLights)));
        for (Light& l : s.lights) fill(S.light, &l);
        s.objects.clear();
        const int objects = pick(0, 6);
        for (int i = 0; i < objects; ++i) {
            SceneObject o;
            fill(S.object, &o);
            // Names: unique when given, never a number, no '.' or '='.
            o.name = coin() ? "" : "obj " + std::to_string(i) + (coin() ? " \"q\"" : "");
            for (const schema::ObjectTable& t : S.object_tables) {
                if (!t.from_file_materials) {
                    fill(*t.spec, t.in(o));
                    continue;
                }
                // Keys a model's materials may give: some set by the preset (recorded), some left to the file.
                for (const KeySpec& k : t.spec->keys) {
                    const bool set = coin();
                    if (set) value(k, t.in(o));
                    if (set || pick(0, 3) == 0) o.markPresetKey(t.spec->name + "." + k.name);
                }
                if (t.spec->validate(t.in(o))) t.spec->assign(t.in(o), t.spec->defaults.get());
            }
            o.instances.count = {pick(1, 4), pick(1, 4), pick(1, 4)};
            if (coin()) o.instances = InstanceSettings{};
            overrides(S.shading, o.shading, s.shading);
            overrides(S.depth, o.depth, s.depth);
            s.objects.push_back(o);
        }
        const int uniforms = pick(0, 3);
        for (int i = 0; i < uniforms; ++i) {
            UniformValue u;
            if (coin()) {
                u.is_bool = true;
                u.values = {double(pick(0, 1))};
            } else {
                const int n = pick(0, 2) == 0 ? 1 : pick(2, 4);
                for (int k = 0; k < n; ++k) u.values.push_back(double(float(real(-100.0, 100.0))));
            }
            s.uniforms["u_" + std::to_string(i)] = u;
        }
        return s;
    }

private:
    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    bool coin() { return pick(0, 1) == 1; }
    double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

    float number(const KeySpec& k) {
        // Wide ranges are sampled where scenes live; open ends are never hit exactly.
        const double lo = std::max(k.range.lo, -1000.0), hi = std::min(k.range.hi, 1000.0);
        if (pick(0, 9) == 0 && !k.range.lo_open) return float(lo);
        double v = real(lo, hi);
        if (k.range.lo_open && v <= k.range.lo) v = lo + (hi - lo) * 0.5;
        return float(v);
    }

    std::string text() {
        static const char* const kWords[] = {"sphere", "cube", "models/x.obj", "ünïcödé", "a \"quoted\" 'word'",
                                             "tab\there", "line\nbreak", "back\\slash", "  spaced  "};
        return kWords[pick(0, 8)];
    }

    void value(const KeySpec& k, void* section) {
        switch (k.type) {
            case KeyType::Bool: k.at<bool>(section) = coin(); break;
            case KeyType::Int:
                k.at<int>(section) = pick(int(std::max(k.range.lo, -1000.0)), int(std::min(k.range.hi, 1000.0)));
                break;
            case KeyType::Float: k.at<float>(section) = number(k); break;
            case KeyType::String: k.at<std::string>(section) = coin() ? text() : ""; break;
            case KeyType::Vec2: for (float& x : k.at<Vec2>(section)) x = number(k); break;
            case KeyType::Vec3: for (float& x : k.at<Vec3>(section)) x = number(k); break;
            case KeyType::Vec4: for (float& x : k.at<Vec4>(section)) x = number(k); break;
            case KeyType::IVec3: for (int& x : k.at<IVec3>(section)) x = pick(1, 8); break;
            case KeyType::Enum: k.setEnumValue(section, k.enums->values[size_t(pick(0, int(k.enums->values.size()) - 1))].second); break;
        }
    }

    void fill(const SectionSpec& spec, void* section) {
        for (const KeySpec& k : spec.keys) {
            if (k.given_offset && !coin()) continue;  // a key with no fixed default, left out
            value(k, section);
            k.setGiven(section);
        }
        if (spec.validate(section)) spec.assign(section, spec.defaults.get());
    }

    template <class Settings>
    void overrides(const SectionSpec& spec, ObjectOverride<Settings>& o, const Settings& scene_value) {
        for (const KeySpec& k : spec.keys) {
            if (!k.object_override || !coin()) continue;
            value(k, &o.values);
            o.keys.push_back(k.name);
        }
        std::sort(o.keys.begin(), o.keys.end());
        // The object's effective settings must keep the section's rules (toon levels 1, custom without files).
        Settings effective = scene_value;
        for (const auto& key : o.keys) spec.find(key)->copy(&o.values, &effective);
        if (spec.validate(&effective)) o = ObjectOverride<Settings>{};
    }

    std::mt19937 rng_;
};

TEST(SceneSchema, AThousandRandomScenesRoundTripEqual) {
    SceneGenerator gen(20261214);
    int several = 0, none = 0;
    for (int i = 0; i < 1000; ++i) {
        const Scene s = gen.next();
        several += s.objects.size() > 1;
        none += s.objects.empty();
        const std::string text = savePresetToString(s);
        Scene back;
        try {
            back = loadPresetFromString(text, "random.toml");
        } catch (const PresetError& e) {
            FAIL() << "scene " << i << ": the writer wrote what the reader refuses: " << e.what() << "\n" << text;
        }
        ASSERT_TRUE(back == s) << "scene " << i << " changed in the round trip:\n" << text << "\nread back as:\n"
                               << savePresetToString(back);
    }
    EXPECT_GT(several, 500);  // the generator covers scenes of several objects, and of none
    EXPECT_GT(none, 50);
}

TEST(SceneSchema, EveryShippedPresetLoadsSavesAndReloadsEqual) {
    int n = 0;
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(SP_SOURCE_DIR) / "presets")) {
        if (entry.path().extension() != ".toml") continue;
        SCOPED_TRACE(entry.path().string());
        const Scene s = loadPresetFile(entry.path().string());
        const Scene back = loadPresetFromString(savePresetToString(s), entry.path().string());
        EXPECT_TRUE(back == s);
        // A scene saved twice is the same text: the writer is deterministic.
        EXPECT_EQ(savePresetToString(back), savePresetToString(s));
        ++n;
    }
    EXPECT_GE(n, 48);
}

TEST(SceneSchema, SceneEqualityNoticesEveryKey) {
    // operator== covers each key: change one, and the scenes differ.
    const schema::Schema& S = schema::presetSchema();
    for (const schema::ObjectTable& t : S.object_tables)
        for (const KeySpec& k : t.spec->keys) {
            Scene a, b;
            void* section = t.in(b.objects[0]);
            switch (k.type) {
                case KeyType::Bool: k.at<bool>(section) = !k.at<bool>(section); break;
                case KeyType::Int: k.at<int>(section) += 1; break;
                case KeyType::Float: k.at<float>(section) += 0.5f; break;
                case KeyType::String: k.at<std::string>(section) += "x"; break;
                case KeyType::Vec2: k.at<Vec2>(section)[1] += 0.5f; break;
                case KeyType::Vec3: k.at<Vec3>(section)[2] += 0.5f; break;
                case KeyType::Vec4: k.at<Vec4>(section)[3] += 0.5f; break;
                case KeyType::IVec3: k.at<IVec3>(section)[0] += 1; break;
                case KeyType::Enum: k.setEnumValue(section, k.enums->values.back().second == k.enumValue(section)
                                                                ? k.enums->values.front().second
                                                                : k.enums->values.back().second);
                    break;
            }
            EXPECT_FALSE(a == b) << t.spec->name << "." << k.name;
        }
}

TEST(SceneSchema, EnumNamesAreSharedWithTheShaderDefines) {
    const auto d = schema::presetSchema().debug_views.defines(int(DebugView::Uv));
    EXPECT_NE(std::find(d.begin(), d.end(), "#define DEBUG_VIEW_UV 3"), d.end());
    EXPECT_NE(std::find(d.begin(), d.end(), "#define DEBUG_VIEW_DEPTH_BUFFER 6"), d.end());
    EXPECT_EQ(d.back(), "#define DEBUG_VIEW DEBUG_VIEW_UV");
    EXPECT_STREQ(toString(DebugView::DepthBuffer), "depth_buffer");
    EXPECT_STREQ(toString(DepthFunc::NotEqual), "notequal");
}

// ---------------------------------------------------------------------------
// [[objects]]

const char* kTwoObjects = R"(
[[objects]]
name = "floor"
[objects.mesh]
source = "plane"
[objects.transform]
scale = [4, 1, 4]

[[objects]]
name = "ball"
visible = false
[objects.material]
color = [1, 0, 0]
[objects.shading]
model = "gouraud"
toon_levels = 3
[objects.depth]
func = "always"
[objects.instances]
count = [3, 1, 2]
spacing = [2, 1, 2]
)";

TEST(SceneObjects, ReadsObjectsWithTheirTablesOverridesAndInstances) {
    PresetLocations where;
    Scene s = loadPresetFromString(kTwoObjects, "two.toml", {}, &where);
    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(s.objects[0].name, "floor");
    EXPECT_EQ(s.objects[0].mesh.source, "plane");
    EXPECT_EQ(s.objects[0].transform.scale, (Vec3{4, 1, 4}));
    EXPECT_TRUE(s.objects[0].visible);
    EXPECT_EQ(s.objects[1].mesh.source, "sphere");  // the [mesh] default
    EXPECT_FALSE(s.objects[1].visible);
    EXPECT_EQ(s.objects[1].material.color, (Vec3{1, 0, 0}));
    EXPECT_EQ(s.objects[1].instances.total(), 6);
    const ShadingSettings sh = effectiveShading(s, s.objects[1]);
    EXPECT_EQ(sh.model, ShadingModel::Gouraud);
    EXPECT_EQ(sh.toon_levels, 3);
    EXPECT_TRUE(sh.cull_backfaces);  // not overridden: the scene's
    EXPECT_EQ(effectiveShading(s, s.objects[0]).model, ShadingModel::Phong);
    EXPECT_EQ(effectiveDepth(s, s.objects[1]).func, DepthFunc::Always);
    EXPECT_EQ(effectiveDepth(s, s.objects[0]).func, DepthFunc::Less);
    EXPECT_EQ(where.at("objects.1.material.color").line, 13);
    EXPECT_EQ(objectKeyPrefix(s, 1), "objects.1.");
}

TEST(SceneObjects, AnObjectOverrideFollowsTheScene) {
    Scene s = loadPresetFromString(std::string(kTwoObjects) + "[shading]\nwireframe = true\n", "two.toml");
    EXPECT_TRUE(effectiveShading(s, s.objects[1]).wireframe);   // the scene's, not overridden
    EXPECT_EQ(effectiveShading(s, s.objects[1]).toon_levels, 3);  // the object's
}

TEST(SceneObjects, ErrorsNameTheObjectKeyAndLine) {
    auto e = errorOf("[[objects]]\n[objects.material]\nambient = 2\n", {}, "o.toml");
    EXPECT_EQ(e.key, "objects.0.material.ambient");
    EXPECT_EQ(e.line, 3);
    e = errorOf("[[objects]]\nname = \"a\"\n[[objects]]\nname = \"a\"\n");
    EXPECT_EQ(e.key, "objects.1.name");
    EXPECT_NE(e.message.find("already the name of objects.0"), std::string::npos) << e.message;
    e = errorOf("[[objects]]\nname = \"12\"\n");
    EXPECT_NE(e.message.find("must not be a number"), std::string::npos);
    e = errorOf("[[objects]]\n[objects.shading]\nvertex = \"a.vert\"\n");
    EXPECT_EQ(e.key, "objects.0.shading.vertex");
    EXPECT_NE(e.message.find("scene-wide"), std::string::npos) << e.message;
    e = errorOf("[[objects]]\n[objects.shading]\ntoon_levels = 1\n");
    EXPECT_EQ(e.key, "objects.0.shading.toon_levels");
    e = errorOf("[[objects]]\n[objects.instances]\ncount = [1024, 1024, 2]\n");
    EXPECT_EQ(e.key, "objects.0.instances.count");
    e = errorOf("[[objects]]\n[objects.instances]\ncount = [0, 1, 1]\n");
    EXPECT_NE(e.message.find("element 0 must be in [1, "), std::string::npos) << e.message;
    e = errorOf("[[objects]]\nsize = 3\n");
    EXPECT_EQ(e.key, "objects.0.size");
    EXPECT_EQ(e.message, "unknown key");
    std::string many;
    for (int i = 0; i < 257; ++i) many += "[[objects]]\n";
    e = errorOf(many);
    EXPECT_NE(e.message.find("at most 256 objects, got 257"), std::string::npos) << e.message;
}

TEST(SceneObjects, MixingTopLevelObjectTablesWithObjectsNamesBothLines) {
    auto e = errorOf("[material]\ncolor = [1, 0, 0]\n\n[[objects]]\nname = \"a\"\n", {}, "mix.toml");
    EXPECT_EQ(e.line, 1);
    EXPECT_EQ(e.key, "material");
    EXPECT_NE(e.message.find("(line 4)"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("[objects.material]"), std::string::npos) << e.message;
}

TEST(SceneObjects, AOneObjectSceneSavesInTheFormWithoutObjects) {
    Scene s = loadPresetFromString("[mesh]\nsource = \"cube\"\n", "one.toml");
    const std::string text = savePresetToString(s);
    EXPECT_EQ(text.find("[[objects]]"), std::string::npos) << text;
    EXPECT_NE(text.find("[mesh]"), std::string::npos);
    s.objects[0].name = "box";  // a name needs [[objects]] to be kept
    EXPECT_NE(savePresetToString(s).find("[[objects]]"), std::string::npos);
    EXPECT_TRUE(loadPresetFromString(savePresetToString(s), "one.toml") == s);
}

TEST(SceneObjects, SetAddressesAnObjectByIndexOrName) {
    Scene s = loadPresetFromString(kTwoObjects, "two.toml",
                                   {{"objects.1.material.ambient", "0.5"}, {"objects.floor.material.color", "[0, 1, 0]"},
                                    {"objects.ball.instances.count", "[1, 1, 1]"}});
    EXPECT_EQ(s.objects[1].material.ambient, 0.5f);
    EXPECT_EQ(s.objects[0].material.color, (Vec3{0, 1, 0}));
    EXPECT_EQ(s.objects[1].instances.total(), 1);
    // A new object at the end, as with lights.
    s = loadPresetFromString(kTwoObjects, "two.toml", {{"objects.2.mesh.source", "\"cube\""}});
    ASSERT_EQ(s.objects.size(), 3u);
    EXPECT_EQ(s.objects[2].mesh.source, "cube");
}

TEST(SceneObjects, SetOfAnObjectKeyOnSeveralObjectsSaysHowToAddressOne) {
    auto e = errorOf(kTwoObjects, {{"material.color", "[1, 0, 0]"}});
    EXPECT_TRUE(e.from_override);
    EXPECT_NE(e.message.find("the scene has 2 objects"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("objects.0.material.color"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("objects.floor.material.color"), std::string::npos) << e.message;
    e = errorOf(kTwoObjects, {{"objects.table.material.color", "[1, 0, 0]"}});
    EXPECT_NE(e.message.find("no object is named \"table\""), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("\"floor\", \"ball\""), std::string::npos) << e.message;
    // One object under [[objects]]: material.color means it.
    Scene one = loadPresetFromString("[[objects]]\nname = \"a\"\n", "one.toml", {{"material.ambient", "0.25"}});
    EXPECT_EQ(one.objects[0].material.ambient, 0.25f);
}

TEST(SceneObjects, DepthKeysAreReadAndChecked) {
    Scene s = loadPresetFromString("[depth]\ntest = false\nwrite = false\nfunc = \"gequal\"\n", "d.toml");
    EXPECT_FALSE(s.depth.test);
    EXPECT_FALSE(s.depth.write);
    EXPECT_EQ(s.depth.func, DepthFunc::GEqual);
    auto e = errorOf("[depth]\nfunc = \"lesser\"\n");
    EXPECT_NE(e.message.find("\"less\", \"lequal\", \"greater\""), std::string::npos) << e.message;
}

TEST(SceneObjects, MeshNormalsAndWeldAreKeys) {
    Scene s = loadPresetFromString("[mesh]\nsource = \"cube\"\nnormals = \"smooth\"\nweld = true\n", "n.toml");
    EXPECT_EQ(s.objects[0].mesh.normals, MeshNormals::Smooth);
    EXPECT_TRUE(s.objects[0].mesh.weld);
    auto e = errorOf("[mesh]\nnormals = \"round\"\n");
    EXPECT_EQ(e.message, "expected one of \"file\", \"smooth\", \"flat\", got \"round\"");
}

}  // namespace
}  // namespace sp
