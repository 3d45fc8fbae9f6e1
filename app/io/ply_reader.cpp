#include "io/ply_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "core/bounded_read.h"
#include "core/file_names.h"
#include "io/chunked_input.h"

namespace sp {

namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxHeader = size_t(64) << 10;
constexpr size_t kMaxProperties = 256;
constexpr size_t kMaxPolygon = 1024;  // corners of one face

enum class Type { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

bool parseType(std::string_view s, Type& t) {
    static const std::pair<const char*, Type> kNames[] = {
        {"char", Type::Int8},     {"int8", Type::Int8},     {"uchar", Type::Uint8},   {"uint8", Type::Uint8},
        {"short", Type::Int16},   {"int16", Type::Int16},   {"ushort", Type::Uint16}, {"uint16", Type::Uint16},
        {"int", Type::Int32},     {"int32", Type::Int32},   {"uint", Type::Uint32},   {"uint32", Type::Uint32},
        {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64}};
    for (const auto& [name, type] : kNames)
        if (s == name) {
            t = type;
            return true;
        }
    return false;
}

size_t typeSize(Type t) {
    switch (t) {
        case Type::Int8: case Type::Uint8: return 1;
        case Type::Int16: case Type::Uint16: return 2;
        case Type::Int32: case Type::Uint32: case Type::Float32: return 4;
        case Type::Float64: return 8;
    }
    return 1;
}

// What a vertex property means to the mesh.
enum class Role { None, X, Y, Z, NX, NY, NZ, U, V, Red, Green, Blue };

Role roleOf(std::string_view n) {
    static const std::pair<const char*, Role> kNames[] = {
        {"x", Role::X},          {"y", Role::Y},          {"z", Role::Z},         {"nx", Role::NX},
        {"ny", Role::NY},        {"nz", Role::NZ},        {"s", Role::U},         {"t", Role::V},
        {"u", Role::U},          {"v", Role::V},          {"texture_u", Role::U}, {"texture_v", Role::V},
        {"texture_s", Role::U},  {"texture_t", Role::V},  {"red", Role::Red},     {"green", Role::Green},
        {"blue", Role::Blue},    {"diffuse_red", Role::Red}, {"diffuse_green", Role::Green}, {"diffuse_blue", Role::Blue}};
    for (const auto& [name, role] : kNames)
        if (n == name) return role;
    return Role::None;
}

struct Property {
    std::string name;
    Type type = Type::Float32;
    bool list = false;
    Type count_type = Type::Uint8;
    Role role = Role::None;
};

struct Element {
    std::string name;
    size_t count = 0;
    std::vector<Property> properties;
    // The fewest bytes (binary) or characters (ASCII) one item takes: counts are checked against it.
    size_t leastBytes(bool ascii) const {
        size_t n = 0;
        for (const Property& p : properties) n += ascii ? 2 : p.list ? typeSize(p.count_type) : typeSize(p.type);
        return std::max<size_t>(n, 1);
    }
};

enum class Format { Ascii, Little, Big };

class PlyParser {
public:
    PlyParser(ChunkedInput& in, const std::string& path, size_t file_size) : in_(in), path_(path), file_size_(file_size) {}

    LoadedModel parse() {
        readHeader();
        LoadedModel out;
        for (const Element& e : elements_) {
            if (e.name == "vertex") readVertices(e, out.mesh);
            else if (e.name == "face") readFaces(e, out.mesh);
            else
                for (size_t i = 0; i < e.count; ++i) {
                    for (const Property& p : e.properties) skipProperty(p);
                    endItem();
                }
        }
        return finish(std::move(out));
    }

private:
    [[noreturn]] void fail(const std::string& why) const { throw AssetError(path_, why); }
    void endItem() {
        if (format_ == Format::Ascii) in_.nextLine();
    }

    void readHeader() {
        std::string_view line;
        if (!in_.line(line, 256) || line != "ply") fail("not a PLY file (its first line is not \"ply\")");
        bool have_format = false;
        while (true) {
            if (!in_.line(line, 4096) || in_.consumed() > kMaxHeader) fail("its header has no end_header within " + std::to_string(kMaxHeader / 1024) + " KiB");
            std::vector<std::string_view> w = words(line);
            if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
            if (w[0] == "end_header") break;
            if (w[0] == "format" && w.size() >= 2) {
                have_format = true;
                if (w[1] == "ascii") format_ = Format::Ascii;
                else if (w[1] == "binary_little_endian") format_ = Format::Little;
                else if (w[1] == "binary_big_endian") format_ = Format::Big;
                else fail("unknown PLY format " + std::string(w[1]));
            } else if (w[0] == "element" && w.size() == 3) {
                Element e;
                e.name = std::string(w[1]);
                unsigned long long count = 0;
                if (std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ec != std::errc() || count > (1ull << 31))
                    fail("element " + e.name + ": not a count: " + std::string(w[2]));
                e.count = size_t(count);
                elements_.push_back(std::move(e));
            } else if (w[0] == "property" && !elements_.empty()) {
                Property p;
                const bool list = w.size() == 5 && w[1] == "list";
                if (!(list || w.size() == 3) || (list && !parseType(w[2], p.count_type)) || !parseType(w[list ? 3 : 1], p.type))
                    fail("a property line this reader does not know: " + std::string(line.substr(0, 200)));
                p.list = list;
                p.name = std::string(w.back());
                if (elements_.back().name == "vertex" && !list) p.role = roleOf(p.name);
                if (elements_.back().properties.size() >= kMaxProperties) fail("more than 256 properties in an element");
                elements_.back().properties.push_back(std::move(p));
            }  // anything else (an exporter's note without "comment") is skipped, as other readers do
        }
        if (!have_format) fail("its header names no format");
        // Every count must fit in the bytes after the header: nothing is allocated for what is not there.
        const size_t body = file_size_ > in_.consumed() ? file_size_ - in_.consumed() : 0;
        size_t least = 0;
        for (const Element& e : elements_) {
            const size_t each = e.leastBytes(format_ == Format::Ascii);
            if (e.count > (body - std::min(body, least)) / each)
                fail("its header claims " + std::to_string(e.count) + " " + e.name + " elements, more than the " +
                     std::to_string(body) + " bytes after the header can hold");
            least += e.count * each;
        }
    }

    static std::vector<std::string_view> words(std::string_view s) {
        std::vector<std::string_view> out;
        size_t i = 0;
        while (i < s.size() && out.size() < 8) {
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
            size_t j = i;
            while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
            if (j > i) out.push_back(s.substr(i, j - i));
            i = j;
        }
        return out;
    }

    // One value of type `t`, as a double (exact for every PLY type).
    double value(Type t) {
        if (format_ == Format::Ascii) {
            std::string_view tok;
            if (!in_.token(tok)) {
                if (!in_.need(1)) fail("the file ends inside its data");
                return std::nan("");  // a short line: the value is missing
            }
            double v = 0.0;
            const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
            if (r.ec == std::errc::result_out_of_range) return tok.front() == '-' ? -HUGE_VAL : HUGE_VAL;
            if (r.ec != std::errc() || r.ptr != tok.data() + tok.size()) fail("not a number: " + std::string(tok.substr(0, 40)));
            return v;
        }
        const size_t n = typeSize(t);
        if (!in_.need(n)) fail("the file ends inside its data");
        unsigned char b[8];
        std::memcpy(b, in_.data(), n);
        in_.skip(n);
        if (format_ == Format::Big) std::reverse(b, b + n);
        switch (t) {
            case Type::Int8: return double(int8_t(b[0]));
            case Type::Uint8: return double(b[0]);
            case Type::Int16: { int16_t v; std::memcpy(&v, b, 2); return v; }
            case Type::Uint16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
            case Type::Int32: { int32_t v; std::memcpy(&v, b, 4); return v; }
            case Type::Uint32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
            case Type::Float32: { float v; std::memcpy(&v, b, 4); return v; }
            case Type::Float64: { double v; std::memcpy(&v, b, 8); return v; }
        }
        return 0.0;
    }

    size_t listCount(const Property& p) {
        const double n = value(p.count_type);
        if (std::isnan(n) && format_ == Format::Ascii) return 0;  // missing from a short line
        if (!(n >= 0.0) || n > double(kMaxPolygon)) fail("a list of " + std::to_string(n) + " items (at most 1024)");
        return size_t(n);
    }

    void skipProperty(const Property& p) {
        const size_t n = p.list ? listCount(p) : 1;
        for (size_t k = 0; k < n; ++k) value(p.type);
    }

    void readVertices(const Element& e, MeshData& mesh) {
        mesh.vertices.resize(e.count);
        bool has[12] = {};
        for (const Property& p : e.properties) has[int(p.role)] = true;
        normals_ = has[int(Role::NX)] && has[int(Role::NY)] && has[int(Role::NZ)];
        uvs_ = has[int(Role::U)] && has[int(Role::V)];
        colors_ = has[int(Role::Red)] && has[int(Role::Green)] && has[int(Role::Blue)];
        bad_.assign(e.count, false);
        for (size_t i = 0; i < e.count; ++i) {
            Vertex& v = mesh.vertices[i];
            for (const Property& p : e.properties) {
                if (p.list) {
                    skipProperty(p);
                    continue;
                }
                // A double beyond float's range is infinite (a plain conversion of it is undefined).
                const double d = value(p.type);
                const float x = std::fabs(d) > double(std::numeric_limits<float>::max()) ? float(d > 0 ? INFINITY : -INFINITY) : float(d);
                // Colours: integers are 0..max of their type, floats 0..1.
                const float c = p.type == Type::Uint8 ? x / 255.0f : p.type == Type::Uint16 ? x / 65535.0f : x;
                switch (p.role) {
                    case Role::X: v.position.x = x; break;
                    case Role::Y: v.position.y = x; break;
                    case Role::Z: v.position.z = x; break;
                    case Role::NX: v.normal.x = x; break;
                    case Role::NY: v.normal.y = x; break;
                    case Role::NZ: v.normal.z = x; break;
                    case Role::U: v.uv.x = x; break;
                    case Role::V: v.uv.y = x; break;
                    case Role::Red: v.color.r = c; break;
                    case Role::Green: v.color.g = c; break;
                    case Role::Blue: v.color.b = c; break;
                    case Role::None: break;
                }
            }
            endItem();
            bad_[i] = !(std::isfinite(v.position.x) && std::isfinite(v.position.y) && std::isfinite(v.position.z));
            if (normals_ && !(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) && std::isfinite(v.normal.z) &&
                              glm::length(v.normal) > 0.0f))
                bad_normals_ = true;
        }
    }

    void readFaces(const Element& e, MeshData& mesh) {
        const size_t vertices = mesh.vertices.size();
        mesh.indices.reserve(e.count * 3);
        faces_ = faces_ || e.count > 0;
        uint32_t corners[kMaxPolygon];
        for (size_t f = 0; f < e.count; ++f) {
            for (const Property& p : e.properties) {
                if (!p.list || (p.name != "vertex_indices" && p.name != "vertex_index")) {
                    skipProperty(p);
                    continue;
                }
                const size_t n = listCount(p);
                bool ok = n >= 3;
                for (size_t k = 0; k < n; ++k) {
                    const double id = value(p.type);
                    ok = ok && id >= 0.0 && id < double(vertices) && !bad_[size_t(id)];
                    corners[k] = ok ? uint32_t(id) : 0;
                }
                if (!ok) {
                    ++skipped_;
                    continue;
                }
                for (size_t k = 1; k + 1 < n; ++k) mesh.indices.insert(mesh.indices.end(), {corners[0], corners[k], corners[k + 1]});
            }
            endItem();
        }
    }

    LoadedModel finish(LoadedModel out) {
        MeshData& mesh = out.mesh;
        if (!faces_)
            for (size_t i = 0; i < mesh.vertices.size(); ++i)
                if (!bad_[i]) mesh.point_indices.push_back(uint32_t(i));
        if (!normals_ || bad_normals_) {
            if (bad_normals_) out.warnings.push_back("some vertices have invalid normals; computed them all from the faces");
            computeSmoothNormals(mesh);
        }
        out.origin = {normals_ && !bad_normals_, uvs_, colors_};
        summarizeModel(out, skipped_, degenerateTriangleCount(mesh), path_);
        return out;
    }

    ChunkedInput& in_;
    std::string path_;
    size_t file_size_;
    Format format_ = Format::Ascii;
    std::vector<Element> elements_;
    std::vector<bool> bad_;  // vertices with a non-finite position
    bool normals_ = false, uvs_ = false, colors_ = false, bad_normals_ = false, faces_ = false;
    size_t skipped_ = 0;
};

}  // namespace

bool isPlyFile(const std::string& path) { return lowerExtension(path) == ".ply"; }

LoadedModel readPlyBytes(const std::string& bytes, const std::string& path) {
    ChunkedInput in(nullptr, &bytes, path);
    return PlyParser(in, path, bytes.size()).parse();
}

LoadedModel readPlyFile(const std::string& path, const ImportProgress& progress) {
    return readModelInChunks(path, progress, [&](ChunkedInput& in, size_t size) { return PlyParser(in, path, size).parse(); });
}

}  // namespace sp
