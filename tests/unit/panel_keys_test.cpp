// Every panel widget made from the schema names a key the schema has. ui::keyWidget draws nothing
// for a key it cannot find, so a misspelt key would silently leave a panel without its widget: this
// reads each keyWidget call of app/ui and app/window and looks its section and key up in the schema.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "source_file.h"

#include "scene/schema.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

using sp::test::readSourceFile;

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\n");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\n") - a + 1);
}

// The schema's sections by their member names in schema::Schema.
const schema::SectionSpec* sectionNamed(const std::string& member) {
    const schema::Schema& S = schema::presetSchema();
    const std::map<std::string, const schema::SectionSpec*> sections = {
        {"top", &S.top},         {"camera", &S.camera},         {"shading", &S.shading},
        {"light", &S.light},     {"fog", &S.fog},               {"background", &S.background},
        {"output", &S.output},   {"debug", &S.debug},           {"skybox", &S.skybox},
        {"environment", &S.environment}, {"depth", &S.depth},   {"compare", &S.compare},
        {"mesh", &S.mesh},       {"transform", &S.transform},   {"material", &S.material},
        {"texture", &S.texture}, {"normal_map", &S.normal_map}, {"parallax", &S.parallax},
        {"object", &S.object},   {"instances", &S.instances},   {"animation", &S.animation},
        {"animation_light", &S.animation_light}, {"animation_object", &S.animation_object}};
    const auto it = sections.find(member);
    return it == sections.end() ? nullptr : it->second;
}

// The first two arguments of the call whose '(' is at `open`, split at top-level commas.
std::vector<std::string> firstArguments(const std::string& text, size_t open) {
    std::vector<std::string> args;
    std::string cur;
    int depth = 0;
    bool in_string = false;
    for (size_t i = open + 1; i < text.size() && args.size() < 2; ++i) {
        const char c = text[i];
        if (in_string) {
            cur += c;
            if (c == '\\' && i + 1 < text.size()) cur += text[++i];
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == '"') in_string = true;
        if (c == '(') ++depth;
        if (c == ')' && depth-- == 0) {
            args.push_back(trim(cur));
            break;
        }
        if (c == ',' && depth == 0) {
            args.push_back(trim(cur));
            cur.clear();
            continue;
        }
        cur += c;
    }
    return args;
}

// "file:line: ..." for each keyWidget call of `text` whose section or key the schema does not have.
std::vector<std::string> checkPanelKeys(const std::string& file, const std::string& text, size_t* checked = nullptr) {
    std::vector<std::string> out;
    const std::string call = "keyWidget(", whole = "schema::presetSchema().";
    for (size_t at = text.find(call); at != std::string::npos; at = text.find(call, at + 1)) {
        // The declaration and definition themselves take a SectionSpec parameter.
        if (text.compare(at > 5 ? at - 5 : 0, 5, "bool ") == 0) continue;
        const std::vector<std::string> args = firstArguments(text, at + call.size() - 1);
        const std::string where = file + ":" + std::to_string(std::count(text.begin(), text.begin() + long(at), '\n') + 1) + ": ";
        if (args.size() < 2 || args[1].size() < 2 || args[1].front() != '"') continue;  // a key computed from the schema
        const std::string key = args[1].substr(1, args[1].size() - 2);
        std::string section;
        if (args[0].rfind(whole, 0) == 0) section = args[0].substr(whole.size());
        else if (args[0].rfind("S.", 0) == 0) section = args[0].substr(2);
        else if (args[0] == "S") {
            // The nearest `const auto& S = schema::presetSchema().SECTION;` above the call.
            const size_t def = text.rfind("S = " + whole, at);
            if (def != std::string::npos) {
                const size_t from = def + 4 + whole.size();
                section = text.substr(from, text.find_first_of(";\n", from) - from);
            }
        }
        const schema::SectionSpec* spec = sectionNamed(section);
        if (!spec) {
            out.push_back(where + "keyWidget(" + args[0] + ", \"" + key + "\"): cannot tell which section of the schema");
            continue;
        }
        if (!spec->find(key)) out.push_back(where + "keyWidget names " + section + "." + key + ", which the schema does not have");
        if (checked) ++*checked;
    }
    return out;
}

TEST(PanelKeys, EveryWidgetNamesAKeyTheSchemaHas) {
    std::vector<std::string> violations;
    size_t checked = 0;
    for (const char* folder : {"ui", "window"})
        for (const auto& e : fs::directory_iterator(fs::path(SP_SOURCE_DIR) / "app" / folder))
            if (e.path().extension() == ".cpp")
                for (const std::string& v :
                     checkPanelKeys(std::string(folder) + "/" + e.path().filename().string(), readSourceFile(e.path()), &checked))
                    violations.push_back(v);
    EXPECT_GT(checked, 50u);
    std::string all;
    for (const std::string& v : violations) all += v + "\n";
    EXPECT_TRUE(violations.empty()) << all;
}

TEST(PanelKeys, AMisspeltKeyOrAnUnknownSectionIsNamed) {
    const std::string text =
        "bool f() {\n    const auto& S = schema::presetSchema().fog;\n    c |= ui::keyWidget(S, \"distance\", &f);\n"
        "    c |= ui::keyWidget(S, \"distnace\", &f, \"d\");\n    c |= ui::keyWidget(schema::presetSchema().mesh, \"weld\", &m);\n"
        "    c |= ui::keyWidget(other, \"x\", &m);\n    c |= ui::keyWidget(spec, key, &o);\n}\n";
    size_t checked = 0;
    const std::vector<std::string> v = checkPanelKeys("ui/x.cpp", text, &checked);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0], "ui/x.cpp:4: keyWidget names fog.distnace, which the schema does not have");
    EXPECT_EQ(v[1], "ui/x.cpp:6: keyWidget(other, \"x\"): cannot tell which section of the schema");
    EXPECT_EQ(checked, 3u);
}

}  // namespace
}  // namespace sp
