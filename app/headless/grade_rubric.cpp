#include "headless/grade_rubric.h"

#include <cmath>
#include <filesystem>
#include <set>

#include <toml++/toml.h>

#include "core/bounded_read.h"

namespace sp {

namespace fs = std::filesystem;

namespace {
constexpr size_t kMaxRubricBytes = size_t(1) << 20;
constexpr size_t kMaxTests = 256;
}  // namespace

// The reference: a rubric when it holds [[tests]], else one preset worth 100.
std::vector<RubricTest> readRubric(const std::string& reference, const CompareThresholds& thresholds) {
    std::string text;
    try {
        text = readRegularFile(reference, kMaxRubricBytes * 16);
    } catch (const FileRefused& e) {
        throw GradeError("--reference " + std::string(e.what()));
    }
    toml::table root;
    try {
        root = toml::parse(text, reference);
    } catch (const toml::parse_error& e) {
        throw GradeError(reference + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
    }
    const toml::node* tests = root.get("tests");
    if (!tests) return {RubricTest{fs::path(reference).stem().string(), reference, 100.0, thresholds}};
    auto fail = [&](const toml::node* n, const std::string& key, const std::string& why) -> GradeError {
        return GradeError(reference + ":" + std::to_string(n ? n->source().begin.line : 0) + ": " + key + ": " + why);
    };
    for (auto&& [k, v] : root)
        if (k.str() != "tests") throw fail(&v, std::string(k.str()), "unknown key (a rubric holds [[tests]])");
    const toml::array* arr = tests->as_array();
    if (!arr || arr->empty()) throw fail(tests, "tests", "expected [[tests]] tables, each with a preset");
    if (arr->size() > kMaxTests) throw fail(tests, "tests", "at most 256 tests");
    const fs::path base = fs::path(reference).parent_path();
    std::vector<RubricTest> out;
    std::set<std::string> names;
    for (size_t i = 0; i < arr->size(); ++i) {
        const std::string key = "tests." + std::to_string(i);
        const toml::table* t = arr->get(i)->as_table();
        if (!t) throw fail(arr->get(i), key, "expected a table");
        RubricTest test;
        test.thresholds = thresholds;
        for (auto&& [k, v] : *t) {
            const std::string name(k.str());
            if (name == "preset" && v.as_string()) {
                test.preset = (base / v.as_string()->get()).string();
            } else if (name == "name" && v.as_string()) {
                test.name = v.as_string()->get();
            } else if ((name == "weight" || name == "fail" || name == "fail_percent") && v.is_number()) {
                const double x = v.as_floating_point() ? v.as_floating_point()->get() : double(v.as_integer()->get());
                const double hi = name == "weight" ? 1e6 : name == "fail" ? 255.0 : 100.0;
                if (!std::isfinite(x) || x < 0.0 || x > hi || (name == "weight" && x == 0.0))
                    throw fail(&v, key + "." + name, "must be in " + std::string(name == "weight" ? "(0, " : "[0, ") +
                                                         std::to_string(int(hi)) + "]");
                if (name == "weight") test.weight = x;
                else if (name == "fail") test.thresholds.fail = x;
                else test.thresholds.fail_percent = x;
            } else {
                throw fail(&v, key + "." + name,
                           name == "preset" || name == "name" ? "expected a string"
                           : name == "weight" || name == "fail" || name == "fail_percent"
                               ? "expected a number"
                               : "unknown key (preset, name, weight, fail, fail_percent)");
            }
        }
        if (test.preset.empty()) throw fail(t, key, "needs preset = \"FILE.toml\"");
        if (test.name.empty()) test.name = fs::path(test.preset).stem().string();
        if (!names.insert(test.name).second) throw fail(t, key + ".name", "\"" + test.name + "\" names two tests");
        out.push_back(test);
    }
    return out;
}

}  // namespace sp
