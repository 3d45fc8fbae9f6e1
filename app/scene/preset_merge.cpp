#include "scene/preset_merge.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <vector>

#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "scene/preset.h"

namespace sp {

namespace {

// One walk of the writer (scene/preset.h), by table and key.
struct Written : PresetVisitor {
    using Key = std::pair<TablePath, std::string>;
    std::vector<Key> order;
    std::map<Key, std::string> text;
    TablePath current;
    void table(TablePath path, bool) override { current = std::move(path); }
    void value(const std::string& key, const std::string& t) override {
        order.push_back({current, key});
        text[{current, key}] = t;
    }
};

Written written(const Scene& s) {
    Written w;
    walkPreset(s, w);
    return w;
}

const toml::node* find(const toml::table& root, const TablePath& path) {
    const toml::node* n = &root;
    for (const PathPart& p : path) {
        const toml::table* t = n->as_table();
        if (!t || !(n = t->get(p.key))) return nullptr;
        if (p.index >= 0) {
            const toml::array* a = n->as_array();
            if (!a || size_t(p.index) >= a->size()) return nullptr;
            n = a->get(size_t(p.index));
        }
    }
    return n;
}

std::string headerOf(const TablePath& path) {
    std::string h;
    for (const PathPart& p : path) h += (h.empty() ? "" : ".") + tomlKeyText(p.key);
    return h;
}

// Byte offsets of toml++'s line:column positions (columns count code points).
class Positions {
public:
    explicit Positions(const std::string& text) : text_(text) {
        starts_.push_back(0);
        for (size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') starts_.push_back(i + 1);
    }
    size_t at(toml::source_position p) const {
        if (p.line == 0 || p.line > starts_.size()) return text_.size();
        size_t i = starts_[p.line - 1];
        for (uint32_t c = 1; c < p.column && i < text_.size() && text_[i] != '\n'; ++c) {
            ++i;
            while (i < text_.size() && (static_cast<unsigned char>(text_[i]) & 0xC0) == 0x80) ++i;
        }
        return i;
    }
    size_t lineStart(uint32_t line) const { return line == 0 || line > starts_.size() ? text_.size() : starts_[line - 1]; }
    // The offset just past the end of `line` (its newline included).
    size_t lineEnd(uint32_t line) const { return line >= starts_.size() ? text_.size() : starts_[line]; }

private:
    const std::string& text_;
    std::vector<size_t> starts_;
};

struct Edit {
    size_t begin, end;
    std::string text;
};

class Merger {
public:
    Merger(const std::string& source, const toml::table& doc) : source_(source), doc_(doc), at_(source) {}

    // `after`'s value of a key that the file's scene writes otherwise (or not at all).
    bool change(const TablePath& table, const std::string& key, const std::string& text, std::string& why) {
        const toml::node* t = find(doc_, table);
        const toml::table* tt = t ? t->as_table() : nullptr;
        if (const toml::node* n = tt ? tt->get(key) : nullptr) {
            edits_.push_back({at_.at(n->source().begin), at_.at(n->source().end), text});
            ++merged_.rewritten;
            return true;
        }
        if (tt && tt->is_inline()) return fail(why, headerOf(table) + " is written inline: a new key does not fit it");
        const std::string line = tomlKeyText(key) + " = " + text + "\n";
        if (table.empty() || tt) {
            const size_t pos = table.empty() ? topLevelEnd() : tableEnd(*tt);
            if (pos == std::string::npos) return fail(why, headerOf(table) + " has no header line of its own");
            edits_.push_back({pos, pos, line});
        } else {
            for (const PathPart& p : table)
                if (p.index >= 0) return fail(why, headerOf(table) + " of an element is not in the file");
            new_tables_[headerOf(table)] += line;
        }
        ++merged_.added;
        return true;
    }

    // A key the file has that the scene no longer writes: its line goes, when the line holds it alone.
    bool remove(const TablePath& table, const std::string& key, std::string& why) {
        const toml::node* t = find(doc_, table);
        const toml::table* tt = t ? t->as_table() : nullptr;
        if (!tt || !tt->get(key)) return true;
        for (auto&& [k, v] : *tt) {
            if (k.str() != key) continue;
            const uint32_t first = k.source().begin.line, last = v.source().end.line;
            const size_t from = at_.lineStart(first);
            if (source_.find_first_not_of(" \t", from) != at_.at(k.source().begin))
                return fail(why, key + " shares its line with another key");
            edits_.push_back({from, at_.lineEnd(last), ""});
            ++merged_.removed;
            return true;
        }
        return true;
    }

    MergedPreset finish() {
        std::string text = source_;
        std::stable_sort(edits_.begin(), edits_.end(), [](const Edit& a, const Edit& b) { return a.begin > b.begin; });
        for (const Edit& e : edits_) text.replace(e.begin, e.end - e.begin, e.text);
        for (const auto& [header, lines] : new_tables_) {
            if (!text.empty() && text.back() != '\n') text += '\n';
            text += "\n[" + header + "]\n" + lines;
        }
        merged_.text = std::move(text);
        return merged_;
    }

private:
    static bool fail(std::string& why, const std::string& reason) {
        why = reason;
        return false;
    }
    // Where a new top-level key goes: before the first table header (keys after one belong to it).
    size_t topLevelEnd() const {
        uint32_t first = 0;
        for (auto&& [k, v] : doc_) {
            const toml::table* t = v.as_table();
            const toml::array* a = v.as_array();
            const bool header = (t && !t->is_inline()) || (a && a->is_array_of_tables());
            if (header && (first == 0 || v.source().begin.line < first)) first = v.source().begin.line;
        }
        if (first == 0) return source_.empty() || source_.back() == '\n' ? source_.size() : std::string::npos;
        return at_.lineStart(first);
    }
    // After the last line of a table's own keys, or after its header when it has none.
    size_t tableEnd(const toml::table& t) const {
        uint32_t last = t.source().begin.line;
        if (last == 0) return std::string::npos;
        for (auto&& [k, v] : t) {
            const toml::table* sub = v.as_table();
            const toml::array* a = v.as_array();
            if ((sub && !sub->is_inline()) || (a && a->is_array_of_tables())) continue;
            last = std::max(last, v.source().end.line);
        }
        const size_t end = at_.lineEnd(last);
        return end > source_.size() || (end == source_.size() && !source_.empty() && source_.back() != '\n')
                   ? std::string::npos
                   : end;
    }

    const std::string& source_;
    const toml::table& doc_;
    Positions at_;
    std::vector<Edit> edits_;
    std::map<std::string, std::string> new_tables_;
    MergedPreset merged_;
};

// Why the file's layout cannot hold the scene's, or "".
std::string layoutChange(const Scene& before, const Scene& after) {
    if (before.lights.size() != after.lights.size())
        return "the scene has " + std::to_string(after.lights.size()) + " lights where the file has " +
               std::to_string(before.lights.size());
    if (before.objects.size() != after.objects.size())
        return "the scene has " + std::to_string(after.objects.size()) + " objects where the file has " +
               std::to_string(before.objects.size());
    if (savesAsTopLevelObject(before) != savesAsTopLevelObject(after))
        return "the object is now written under [[objects]]";
    return "";
}

}  // namespace

std::optional<MergedPreset> mergePresetText(const std::string& source_text, const std::string& source_name,
                                            const Scene& scene, std::string& why) {
    try {
        const Scene before = loadPresetFromString(source_text, source_name);
        if (why = layoutChange(before, scene); !why.empty()) return std::nullopt;
        const toml::table doc = toml::parse(source_text, source_name);
        const Written old_values = written(before), new_values = written(scene);
        Merger merger(source_text, doc);
        for (const Written::Key& k : new_values.order) {
            const auto was = old_values.text.find(k);
            if (was != old_values.text.end() && was->second == new_values.text.at(k)) continue;
            if (!merger.change(k.first, k.second, new_values.text.at(k), why)) return std::nullopt;
        }
        for (const Written::Key& k : old_values.order)
            if (!new_values.text.count(k) && !merger.remove(k.first, k.second, why)) return std::nullopt;
        MergedPreset merged = merger.finish();
        // Read back, it must be the scene saved: anything the edits missed is caught here.
        if (savePresetToString(loadPresetFromString(merged.text, source_name)) != savePresetToString(scene)) {
            why = "the file's layout does not read back as the scene";
            return std::nullopt;
        }
        return merged;
    } catch (const std::exception& e) {
        why = e.what();
        return std::nullopt;
    }
}

PresetSave savePresetKeepingLayout(const Scene& scene, const std::string& path) {
    namespace fs = std::filesystem;
    PresetSave save{path, false, ""};
    std::string source;
    try {
        source = readRegularFile(path, kMaxTextFileBytes);
    } catch (const FileRefused&) {
        savePresetFile(scene, path);  // no file there yet (or none to keep): the writer's layout
        return save;
    }
    std::string why;
    if (const std::optional<MergedPreset> merged = mergePresetText(source, path, scene, why)) {
        writeFileAtomically(path, merged->text);
        save.layout_kept = true;
        return save;
    }
    // Saved beside it: the file as the user wrote it stays.
    const fs::path p(path);
    const std::string stem = (p.parent_path() / p.stem()).string();
    std::error_code ec;
    for (int n = 1; n <= 100; ++n) {
        save.path = stem + (n == 1 ? ".saved.toml" : ".saved-" + std::to_string(n) + ".toml");
        if (!fs::exists(fs::symlink_status(save.path, ec))) break;
    }
    save.note = path + ": its comments and layout cannot hold this scene (" + why + "); saved as " + save.path +
                ", " + path + " is as it was";
    savePresetFile(scene, save.path);
    return save;
}

}  // namespace sp
