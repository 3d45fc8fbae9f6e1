#include "io/obj_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string_view>

#include "core/bounded_read.h"

namespace sp {

namespace {

namespace fs = std::filesystem;

constexpr size_t kChunk = size_t(1) << 20;
constexpr size_t kMaxLine = size_t(16) << 20;  // one logical line, continuations joined
constexpr size_t kMaxEarClip = 128;             // larger polygons are fanned (ear clipping is O(n^2) and more)
constexpr size_t kMaxMtlBytes = size_t(64) << 20;

bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

void skipSpace(const char*& p, const char* end) {
    while (p < end && space(*p)) ++p;
}

std::string_view token(const char*& p, const char* end) {
    skipSpace(p, end);
    const char* s = p;
    while (p < end && !space(*p)) ++p;
    return {s, size_t(p - s)};
}

// A number as OBJ writers write it: a leading '+' allowed, trailing junk of the token ignored ("3.1+e2" is
// 3.1, as assimp reads it). False when the token holds no number.
bool number(const char*& p, const char* end, float& out) {
    skipSpace(p, end);
    if (p < end && *p == '+') ++p;
    if (p >= end || space(*p)) return false;
    auto [q, ec] = std::from_chars(p, end, out);
    if (ec == std::errc::result_out_of_range) {
        // Too large or too small for a float: its sign and size say which.
        double d = 0.0;
        std::from_chars(p, end, d);
        out = std::fabs(d) > 1.0 ? float(d) : 0.0f;
    } else if (ec != std::errc()) {
        while (p < end && !space(*p)) ++p;
        return false;
    }
    p = q;
    while (p < end && !space(*p)) ++p;
    return true;
}

bool integer(const char*& p, const char* end, long long& out) {
    if (p < end && *p == '+') ++p;
    auto [q, ec] = std::from_chars(p, end, out);
    if (ec != std::errc()) return false;
    p = q;
    return true;
}

// The lines of a file or a string, with `\` continuations joined; each at most kMaxLine.
class Lines {
public:
    Lines(FILE* file, const std::string* text, std::string name) : file_(file), text_(text), name_(std::move(name)) {}

    // The next logical line (without its newline); false at the end.
    bool next(std::string_view& line) {
        joined_.clear();
        bool continued = false;
        for (;;) {
            std::string_view piece;
            if (!physical(piece)) {
                if (!continued) return false;
                break;
            }
            const bool more = !piece.empty() && piece.back() == '\\';
            if (more) piece.remove_suffix(1);
            if (!more && !continued) {
                line = piece;
                return true;
            }
            if (joined_.size() + piece.size() > kMaxLine) tooLong();
            joined_.append(piece);
            if (!more) break;
            joined_ += ' ';
            continued = true;
        }
        line = joined_;
        return true;
    }
    size_t lineNumber() const { return number_; }
    std::function<void(size_t bytes_read)> on_chunk;  // after each chunk of a file

private:
    [[noreturn]] void tooLong() const {
        throw AssetError(name_, "line " + std::to_string(number_) + " is longer than " +
                                    std::to_string(kMaxLine >> 20) + " MiB");
    }
    bool physical(std::string_view& out) {
        if (text_) {
            if (pos_ >= text_->size()) return false;
            const size_t nl = text_->find('\n', pos_);
            const size_t stop = nl == std::string::npos ? text_->size() : nl;
            out = std::string_view(*text_).substr(pos_, stop - pos_);
            pos_ = stop + 1;
            ++number_;
            if (out.size() > kMaxLine) tooLong();
            return true;
        }
        for (;;) {
            const char* start = buf_.data() + pos_;
            const char* stop = static_cast<const char*>(std::memchr(start, '\n', buf_.size() - pos_));
            if (stop) {
                out = std::string_view(start, size_t(stop - start));
                pos_ = size_t(stop - buf_.data()) + 1;
                ++number_;
                return true;
            }
            if (eof_) {
                if (pos_ >= buf_.size()) return false;
                out = std::string_view(start, buf_.size() - pos_);
                pos_ = buf_.size();
                ++number_;
                return true;
            }
            // Keep the unfinished line, read the next chunk after it.
            buf_.erase(0, pos_);
            pos_ = 0;
            if (buf_.size() > kMaxLine) {
                ++number_;
                tooLong();
            }
            const size_t had = buf_.size();
            buf_.resize(had + kChunk);
            const size_t got = std::fread(buf_.data() + had, 1, kChunk, file_);
            buf_.resize(had + got);
            read_ += got;
            if (on_chunk) on_chunk(read_);
            if (got < kChunk) {
                if (std::ferror(file_)) throw AssetError(name_, "cannot be read");
                eof_ = true;
            }
        }
    }

    FILE* file_;
    const std::string* text_;
    std::string name_;
    std::string buf_, joined_;
    size_t pos_ = 0, number_ = 0, read_ = 0;
    bool eof_ = false;
};

// A face corner: indices into v, vt, vn (0-based), -1 for none.
struct Corner {
    int64_t v = -1, t = -1, n = -1;
    bool operator==(const Corner&) const = default;
};

// Each distinct corner once: its vertex id. Open addressing, linear probing, at most half full.
class CornerTable {
public:
    uint32_t id(const Corner& c) {
        // Most corners of a position are the first one seen with it (a seam has two or three): that one
        // is remembered by position index, no hashing; the others go through the table.
        const size_t v = size_t(c.v);
        if (v < (size_t(1) << 28)) {
            if (v >= by_position_.size()) by_position_.resize(std::max(v + 1, by_position_.size() * 2), 0);
            uint32_t& first = by_position_[v];
            if (first == 0) {  // the position's first corner: a new vertex, kept out of the table
                keys_.push_back(c);
                first = uint32_t(keys_.size());
                return first - 1;
            }
            if (keys_[first - 1] == c) return first - 1;
        }
        return lookup(c);
    }
    const std::vector<Corner>& keys() const { return keys_; }
    void release() {
        std::vector<uint32_t>().swap(slots_);
        std::vector<uint32_t>().swap(by_position_);
    }

private:
    uint32_t lookup(const Corner& c) {
        if ((keys_.size() + 1) * 2 > slots_.size()) grow();
        size_t i = hash(c) & (slots_.size() - 1);
        for (;;) {
            const uint32_t s = slots_[i];
            if (s == 0) {
                keys_.push_back(c);
                slots_[i] = uint32_t(keys_.size());
                return uint32_t(keys_.size() - 1);
            }
            if (keys_[s - 1] == c) return s - 1;
            i = (i + 1) & (slots_.size() - 1);
        }
    }
    static size_t hash(const Corner& c) {
        uint64_t h = uint64_t(c.v) * 0x9E3779B97F4A7C15ull;
        h ^= (h >> 31) + uint64_t(c.t) * 0xBF58476D1CE4E5B9ull;
        h ^= (h >> 29) + uint64_t(c.n) * 0x94D049BB133111EBull;
        return size_t(h ^ (h >> 32));
    }
    void grow() {
        std::vector<uint32_t> bigger(std::max<size_t>(slots_.size() * 2, 1024), 0);
        for (uint32_t k = 0; k < keys_.size(); ++k) {
            size_t i = hash(keys_[k]) & (bigger.size() - 1);
            while (bigger[i] != 0) i = (i + 1) & (bigger.size() - 1);
            bigger[i] = k + 1;
        }
        slots_.swap(bigger);
    }
    std::vector<uint32_t> slots_;
    std::vector<Corner> keys_;
    std::vector<uint32_t> by_position_;  // vertex id + 1 of the first corner of each position; 0 none
};

// Triangulates a polygon of `ids` (vertex ids) whose positions are `p` into `out`: ear clipping in the
// plane of its Newell normal, so that a concave outline stays filled only inside; a fan when the
// polygon is degenerate, too large or clipping finds no ear.
void triangulate(const std::vector<uint32_t>& ids, const std::vector<glm::vec3>& p, std::vector<uint32_t>& out) {
    const size_t n = ids.size();
    auto fan = [&] {
        for (size_t k = 1; k + 1 < n; ++k) out.insert(out.end(), {ids[0], ids[k], ids[k + 1]});
    };
    if (n == 3 || p.size() != n || n > kMaxEarClip) return fan();
    glm::vec3 normal(0.0f);
    for (size_t i = 0; i < n; ++i) {
        const glm::vec3 &a = p[i], &b = p[(i + 1) % n];
        normal += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const glm::vec3 an = glm::abs(normal);
    if (!(an.x + an.y + an.z > 0.0f)) return fan();
    // Drop the normal's largest axis; keep counter-clockwise about the normal.
    const int drop = an.x >= an.y && an.x >= an.z ? 0 : (an.y >= an.z ? 1 : 2);
    const int u = (drop + 1) % 3, w = (drop + 2) % 3;
    const float sign = normal[drop] >= 0.0f ? 1.0f : -1.0f;
    std::vector<glm::vec2> q(n);
    for (size_t i = 0; i < n; ++i) q[i] = {p[i][u], p[i][w] * sign};
    auto cross = [](glm::vec2 a, glm::vec2 b, glm::vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
    std::vector<size_t> left(n);
    for (size_t i = 0; i < n; ++i) left[i] = i;
    const size_t first = out.size();
    size_t guard = 0;
    while (left.size() > 3 && guard++ < n * n) {
        bool clipped = false;
        for (size_t k = 0; k < left.size(); ++k) {
            const size_t ia = left[(k + left.size() - 1) % left.size()], ib = left[k], ic = left[(k + 1) % left.size()];
            if (cross(q[ia], q[ib], q[ic]) <= 0.0f) continue;  // reflex or flat: not an ear
            bool inside = false;
            for (size_t j : left) {
                // A vertex at one of the ear's corners (a hole's bridge runs there and back) does not block it.
                if (j == ia || j == ib || j == ic || q[j] == q[ia] || q[j] == q[ib] || q[j] == q[ic]) continue;
                if (cross(q[ia], q[ib], q[j]) >= 0.0f && cross(q[ib], q[ic], q[j]) >= 0.0f && cross(q[ic], q[ia], q[j]) >= 0.0f) {
                    inside = true;
                    break;
                }
            }
            if (inside) continue;
            out.insert(out.end(), {ids[ia], ids[ib], ids[ic]});
            left.erase(left.begin() + long(k));
            clipped = true;
            break;
        }
        if (!clipped) {
            out.resize(first);
            return fan();
        }
    }
    out.insert(out.end(), {ids[left[0]], ids[left[1]], ids[left[2]]});
}

// The file a texture statement names, after its options (-bm 0.5, -s 1 1 1, -clamp on, ...).
std::string mapFile(const char* p, const char* end) {
    for (;;) {
        skipSpace(p, end);
        if (p >= end || *p != '-') break;
        const std::string_view option = token(p, end);
        if (option == "-blendu" || option == "-blendv" || option == "-cc" || option == "-clamp" || option == "-imfchan" ||
            option == "-type") {
            token(p, end);
        } else {
            // -bm, -boost, -mm, -o, -s, -t, -texres: up to three numbers.
            for (int k = 0; k < 3; ++k) {
                const char* save = p;
                float f;
                if (!number(p, end, f)) {
                    p = save;
                    break;
                }
            }
        }
    }
    std::string name(p, size_t(end - p));
    while (!name.empty() && space(name.back())) name.pop_back();
    return name;
}

// An MTL file's materials by name.
std::map<std::string, FileMaterial> readMtl(const std::string& path, const fs::path& dir, std::vector<std::string>& warnings) {
    std::map<std::string, FileMaterial> out;
    std::string text;
    try {
        text = readRegularFile(path, kMaxMtlBytes);
    } catch (const FileRefused& e) {
        warnings.push_back("material library " + path + ": " + e.reason + "; drawing with the preset's material");
        return out;
    }
    Lines lines(nullptr, &text, path);
    std::string_view line;
    FileMaterial* m = nullptr;
    std::map<std::string, Vec3> kd;  // Kd by material, applied once map_Kd is known
    auto colour = [](const char* p, const char* end) -> std::optional<Vec3> {
        Vec3 c{};
        for (float& x : c)
            if (!number(p, end, x) || !std::isfinite(x)) return std::nullopt;
        return c;
    };
    auto mean = [](const Vec3& c) { return std::clamp((c[0] + c[1] + c[2]) / 3.0f, 0.0f, 1.0f); };
    while (lines.next(line)) {
        const char* p = line.data();
        const char* end = p + line.size();
        const std::string_view key = token(p, end);
        skipSpace(p, end);
        if (key == "newmtl") {
            std::string name(p, size_t(end - p));
            while (!name.empty() && space(name.back())) name.pop_back();
            m = &out[name];
            m->name = name;
            continue;
        }
        if (!m) continue;
        if (key == "Kd") {
            if (auto c = colour(p, end))
                kd[m->name] = Vec3{std::clamp((*c)[0], 0.0f, 1.0f), std::clamp((*c)[1], 0.0f, 1.0f), std::clamp((*c)[2], 0.0f, 1.0f)};
        } else if (key == "Ka") {
            if (auto c = colour(p, end)) m->ambient = mean(*c);
        } else if (key == "Ks") {
            if (auto c = colour(p, end)) m->specular = mean(*c);
        } else if (key == "Ns") {
            float ns;
            if (number(p, end, ns) && std::isfinite(ns)) m->shininess = std::clamp(ns, 1.0f, 10000.0f);
        } else if (key == "map_Kd") {
            m->diffuse_map = resolveModelTexture(mapFile(p, end), dir);
        } else if (key == "map_Ks") {
            m->specular_map = resolveModelTexture(mapFile(p, end), dir);
        } else if (key == "norm" || key == "map_Kn") {
            m->normal_map = resolveModelTexture(mapFile(p, end), dir);
        } else if ((key == "map_Bump" || key == "map_bump" || key == "bump") && m->normal_map.empty()) {
            m->normal_map = resolveModelTexture(mapFile(p, end), dir);
        }
    }
    // As Blender draws it: with map_Kd the texture alone is the colour.
    for (auto& [name, fm] : out)
        if (auto c = kd.find(name); c != kd.end()) fm.color = fm.diffuse_map.empty() ? c->second : Vec3{1.0f, 1.0f, 1.0f};
    return out;
}

struct ObjParser {
    ObjParser(std::string p, fs::path d) : path(std::move(p)), dir(std::move(d)) {}
    std::string path;
    fs::path dir;
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> colors;  // per position, when any `v` line gave r g b
    bool any_color = false;
    CornerTable corners;
    std::vector<std::vector<uint32_t>> triangles;  // by material slot
    std::vector<std::string> slot_names{""};
    std::map<std::string, size_t> slot_of{{"", 0}};
    size_t slot = 0;
    std::vector<uint32_t> lines, points;
    std::vector<std::string> libraries;
    size_t skipped_faces = 0;
    std::vector<std::string> warnings;

    // The corners of one f / l / p statement as vertex ids; false when one is malformed or 0.
    bool readCorners(const char* p, const char* end, std::vector<uint32_t>& ids, std::vector<glm::vec3>& at) {
        ids.clear();
        at.clear();
        for (;;) {
            skipSpace(p, end);
            if (p >= end) break;
            Corner c;
            int64_t* fields[3] = {&c.v, &c.t, &c.n};
            const size_t counts[3] = {positions.size(), uvs.size(), normals.size()};
            for (int f = 0; f < 3; ++f) {
                if (f > 0) {
                    if (p >= end || *p != '/') break;
                    ++p;
                }
                if (p < end && *p == '/') continue;  // v//vn
                if (p >= end || space(*p)) break;
                long long i = 0;
                if (!integer(p, end, i) || i == 0) return false;
                // Negative: relative to what is defined so far; positive: checked once all is read.
                if (i < 0) {
                    if (-i > (long long)counts[f]) return false;
                    i = (long long)counts[f] + i;
                } else {
                    i -= 1;
                }
                *fields[f] = i;
            }
            while (p < end && !space(*p)) ++p;  // junk after a corner
            if (c.v < 0) return false;
            ids.push_back(corners.id(c));
            if (size_t(c.v) < positions.size()) at.push_back(positions[size_t(c.v)]);
        }
        return !ids.empty();
    }

    void parse(Lines& in) {
        std::string_view line;
        std::vector<uint32_t> ids;
        std::vector<glm::vec3> at;
        triangles.emplace_back();
        while (in.next(line)) {
            const char* p = line.data();
            const char* end = p + line.size();
            skipSpace(p, end);
            if (p >= end || *p == '#') continue;
            const std::string_view key = token(p, end);
            if (key == "v") {
                // x y z, x y z w, x y z r g b or x y z w r g b: the colour is the last three of six or seven.
                float f[7];
                int k = 0;
                while (k < 7 && number(p, end, f[k])) ++k;
                positions.push_back(k >= 3 ? glm::vec3(f[0], f[1], f[2]) : glm::vec3(std::nanf("")));
                if (k >= 6) {
                    if (!any_color) colors.assign(positions.size() - 1, glm::vec3(1.0f));
                    any_color = true;
                }
                if (any_color) colors.push_back(k >= 6 ? glm::vec3(f[k - 3], f[k - 2], f[k - 1]) : glm::vec3(1.0f));
            } else if (key == "vt") {
                glm::vec2 t(0.0f);
                number(p, end, t.x);
                number(p, end, t.y);
                uvs.push_back(t);
            } else if (key == "vn") {
                glm::vec3 n(0.0f);
                for (int k = 0; k < 3; ++k) number(p, end, n[k]);
                normals.push_back(n);
            } else if (key == "f" || key == "fo") {
                if (!readCorners(p, end, ids, at)) {
                    ++skipped_faces;
                    continue;
                }
                if (ids.size() < 3) {
                    if (ids.size() == 2) lines.insert(lines.end(), {ids[0], ids[1]});
                    else points.push_back(ids[0]);
                    continue;
                }
                triangulate(ids, at, triangles[slot]);
            } else if (key == "l") {
                if (!readCorners(p, end, ids, at)) {
                    ++skipped_faces;
                    continue;
                }
                for (size_t k = 0; k + 1 < ids.size(); ++k) lines.insert(lines.end(), {ids[k], ids[k + 1]});
                if (ids.size() == 1) points.push_back(ids[0]);
            } else if (key == "p") {
                if (readCorners(p, end, ids, at)) points.insert(points.end(), ids.begin(), ids.end());
                else ++skipped_faces;
            } else if (key == "usemtl") {
                skipSpace(p, end);
                std::string name(p, size_t(end - p));
                while (!name.empty() && space(name.back())) name.pop_back();
                auto [it, fresh] = slot_of.emplace(name, slot_names.size());
                if (fresh) {
                    slot_names.push_back(name);
                    triangles.emplace_back();
                }
                slot = it->second;
            } else if (key == "mtllib") {
                skipSpace(p, end);
                std::string name(p, size_t(end - p));
                while (!name.empty() && space(name.back())) name.pop_back();
                if (!name.empty() && libraries.size() < 16) libraries.push_back(name);
            }
        }
    }

    // The vertices, from the corners; a corner naming what does not exist (or is not finite) is bad.
    // The parser's arrays are freed once read.
    std::vector<bool> buildVertices(MeshData& mesh, bool& all_normals, bool& all_uvs) {
        const std::vector<Corner>& keys = corners.keys();
        mesh.vertices.resize(keys.size());
        std::vector<bool> bad(keys.size(), false);
        all_normals = !keys.empty();
        all_uvs = !keys.empty();
        auto finite = [](const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
        for (size_t i = 0; i < keys.size(); ++i) {
            const Corner& c = keys[i];
            Vertex& v = mesh.vertices[i];
            if (size_t(c.v) >= positions.size() || !finite(positions[size_t(c.v)]) ||
                (c.t >= 0 && size_t(c.t) >= uvs.size()) || (c.n >= 0 && size_t(c.n) >= normals.size())) {
                bad[i] = true;
                continue;
            }
            v.position = positions[size_t(c.v)];
            if (any_color) v.color = colors[size_t(c.v)];
            if (c.t >= 0) v.uv = uvs[size_t(c.t)];
            else all_uvs = false;
            if (c.n >= 0) {
                const glm::vec3 n = normals[size_t(c.n)];
                const float len = glm::length(n);
                if (finite(n) && len > 0.0f) v.normal = n / len;
                else all_normals = false;
            } else {
                all_normals = false;
            }
        }
        corners.release();
        std::vector<glm::vec3>().swap(positions);
        std::vector<glm::vec3>().swap(normals);
        std::vector<glm::vec2>().swap(uvs);
        std::vector<glm::vec3>().swap(colors);
        return bad;
    }

    // The materials of every mtllib the file names, by name.
    std::map<std::string, FileMaterial> readLibraries(LoadedModel& out) {
        std::map<std::string, FileMaterial> library;
        for (const std::string& lib : libraries) {
            std::string w = lib;
            std::replace(w.begin(), w.end(), '\\', '/');
            const std::string file = resolveModelTexture(w, dir);
            out.dependencies.push_back(file);
            for (auto& [name, m] : readMtl(file, dir, warnings)) library.emplace(name, std::move(m));
        }
        return library;
    }

    // Faces using a bad vertex are dropped; the triangles by material into one list, a part each.
    void buildParts(LoadedModel& out, const std::map<std::string, FileMaterial>& library, const std::vector<bool>& bad) {
        MeshData& mesh = out.mesh;
        bool any_material = false;
        const bool any_bad = std::find(bad.begin(), bad.end(), true) != bad.end();
        for (size_t s = 0; s < triangles.size(); ++s) {
            std::vector<uint32_t>& t = triangles[s];
            const uint32_t first = uint32_t(mesh.indices.size());
            if (!any_bad && mesh.indices.empty()) {
                mesh.indices = std::move(t);  // the common case, one material and nothing bad: no copy
            } else {
                for (size_t k = 0; k + 2 < t.size(); k += 3) {
                    if (bad[t[k]] || bad[t[k + 1]] || bad[t[k + 2]]) {
                        ++skipped_faces;
                        continue;
                    }
                    mesh.indices.insert(mesh.indices.end(), {t[k], t[k + 1], t[k + 2]});
                }
            }
            std::vector<uint32_t>().swap(t);
            if (mesh.indices.size() == first) continue;
            FileMaterial fm;
            if (auto it = library.find(slot_names[s]); it != library.end()) fm = it->second;
            else if (!slot_names[s].empty() && !libraries.empty())
                warnings.push_back("material '" + slot_names[s] + "' is used but no material library defines it");
            any_material |= !fm.empty();
            mesh.parts.push_back({first, uint32_t(mesh.indices.size() - first), uint32_t(out.materials.size())});
            out.materials.push_back(std::move(fm));
        }
        if (!any_material) {
            mesh.parts.clear();
            out.materials.clear();
        }
        for (size_t k = 0; k + 1 < lines.size(); k += 2)
            if (!bad[lines[k]] && !bad[lines[k + 1]]) mesh.line_indices.insert(mesh.line_indices.end(), {lines[k], lines[k + 1]});
        for (uint32_t i : points)
            if (!bad[i]) mesh.point_indices.push_back(i);
    }

    LoadedModel finish() {
        LoadedModel out;
        MeshData& mesh = out.mesh;
        // A point cloud (vertices, no faces) is drawn as its points.
        const bool faces = lines.size() + points.size() > 0 ||
                           std::any_of(triangles.begin(), triangles.end(), [](const auto& t) { return !t.empty(); });
        if (!faces)
            for (size_t i = 0; i < positions.size(); ++i) points.push_back(corners.id(Corner{int64_t(i), -1, -1}));
        bool all_normals = false, all_uvs = false;
        const std::vector<bool> bad = buildVertices(mesh, all_normals, all_uvs);
        buildParts(out, readLibraries(out), bad);
        // Files without (valid) normals get smooth ones: n_i = sum n_t / |sum n_t| per vertex.
        if (!all_normals) {
            const std::vector<Corner>& keys = corners.keys();
            if (!normals.empty() || std::any_of(keys.begin(), keys.end(), [](const Corner& c) { return c.n >= 0; }))
                warnings.push_back("some vertices have no or invalid normals; computed them all from the faces");
            computeSmoothNormals(mesh);
        }
        out.origin = {all_normals, all_uvs, any_color};
        out.warnings = std::move(warnings);
        summarizeModel(out, skipped_faces, degenerateTriangleCount(mesh), path);
        return out;
    }
};

}  // namespace

LoadedModel readObjText(const std::string& bytes, const std::string& path) {
    ObjParser parser(path, fs::path(path).parent_path());
    Lines in(nullptr, &bytes, path);
    parser.parse(in);
    return parser.finish();
}

LoadedModel readObjFile(const std::string& path, const ImportProgress& progress) {
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw AssetError(path, "cannot be opened for reading");
    std::error_code ec;
    const double size = double(fs::file_size(path, ec));
    ObjParser parser(path, fs::path(path).parent_path());
    Lines in(file.get(), nullptr, path);
    if (progress && size > 0.0)
        in.on_chunk = [&](size_t read) { progress(LoadPhase::Read, float(std::min(1.0, double(read) / size))); };
    parser.parse(in);
    file.reset();
    if (progress) progress(LoadPhase::Import, -1.0f);
    return parser.finish();
}

}  // namespace sp
