// tinyobjloader's parse of an OBJ (triangulated, MTL read), for comparison in bench/model_bench.sh.
//   tinyobj_bare FILE   prints "triangles N"
#include <cstdio>

#include <tiny_obj_loader.h>

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(argv[1], config)) {
        std::fprintf(stderr, "%s\n", reader.Error().c_str());
        return 1;
    }
    unsigned long long triangles = 0;
    for (const auto& s : reader.GetShapes()) triangles += s.mesh.num_face_vertices.size();
    std::printf("triangles %llu\n", triangles);
    return 0;
}
