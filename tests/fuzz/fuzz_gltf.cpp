// libFuzzer: the glTF / GLB scene loader, with every accessor read and the tangents it makes. The
// bytes are written to a file (the loader reads files, as texstitch does) named .glb when they
// start with glTF's magic, else .gltf. A load must succeed with a well-formed scene or fail with
// one line naming the file.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "texstitch/io/files.h"
#include "texstitch/io/model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace texstitch;
    const bool glb =
        size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
    static const std::string dir = [] {
        char tmpl[] = "/tmp/texstitch-fuzz-XXXXXX";
        const char* d = mkdtemp(tmpl);
        return std::string(d ? d : "/tmp");
    }();
    const std::string path = dir + (glb ? "/fuzz.glb" : "/fuzz.gltf");
    if (!io::write_file_atomic(path, std::vector<std::uint8_t>(data, data + size)).empty())
        return 0;
    io::LoadLimits limits;
    limits.max_triangles = 1'000'000;
    limits.max_image_dimension = 1024;
    io::Model m;
    const std::string e = io::load_model(path, &m, limits);
    if (!e.empty()) {
        if (e.find(glb ? "fuzz.glb" : "fuzz.gltf") == std::string::npos ||
            e.find('\n') != std::string::npos)
            std::abort();
        return 0;
    }
    // A scene that loaded is what the stitch may index without checks.
    for (const Primitive& p : m.scene.primitives) {
        if (p.indices.size() % 3) std::abort();
        for (std::uint32_t v : p.indices)
            if (v >= p.positions.size()) std::abort();
        if (!p.corner_tangents.empty() && p.corner_tangents.size() != p.indices.size())
            std::abort();
        for (const auto& uv : p.uv_sets)
            if (uv.size() != p.positions.size()) std::abort();
    }
    if (m.scene.image_sizes.size() != m.images.size()) std::abort();
    return 0;
}
