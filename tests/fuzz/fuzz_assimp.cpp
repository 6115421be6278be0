// libFuzzer: the Assimp scene loader (FBX binary and ASCII, Collada, 3DS, ...), with every index
// it checks and the tangents it makes. The bytes are written to a file (Assimp picks its importer
// by the file, as texstitch does) named by their content: .fbx for FBX's binary or ASCII start,
// .dae for XML, .3ds for a 3DS main chunk, else .fbx. A load must succeed with a well-formed
// scene or fail with one line naming the file.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "texstitch/io/files.h"
#include "texstitch/io/model.h"

namespace {

const char* extension_for(const std::uint8_t* data, std::size_t size) {
    const auto starts = [&](const char* s) {
        const std::size_t n = std::strlen(s);
        return size >= n && std::memcmp(data, s, n) == 0;
    };
    if (starts("<?xml") || starts("<COLLADA")) return ".dae";
    if (size >= 2 && data[0] == 0x4D && data[1] == 0x4D) return ".3ds";
    return ".fbx";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace texstitch;
    static const std::string dir = [] {
        char tmpl[] = "/tmp/texstitch-fuzz-XXXXXX";
        const char* d = mkdtemp(tmpl);
        return std::string(d ? d : "/tmp");
    }();
    const std::string name = std::string("fuzz") + extension_for(data, size);
    const std::string path = dir + "/" + name;
    if (!io::write_file_atomic(path, std::vector<std::uint8_t>(data, data + size)).empty())
        return 0;
    io::LoadLimits limits;
    limits.max_triangles = 1'000'000;
    limits.max_image_dimension = 1024;
    io::Model m;
    const std::string e = io::load_model(path, &m, limits);
    if (!e.empty()) {
        if (e.find(name) == std::string::npos || e.find('\n') != std::string::npos) std::abort();
        return 0;
    }
    for (const Primitive& p : m.scene.primitives) {
        if (p.indices.size() % 3) std::abort();
        for (std::uint32_t v : p.indices)
            if (v >= p.positions.size()) std::abort();
        if (!p.normals.empty() && p.normals.size() != p.positions.size()) std::abort();
        if (!p.corner_tangents.empty() && p.corner_tangents.size() != p.indices.size())
            std::abort();
        for (const auto& uv : p.uv_sets)
            if (uv.size() != p.positions.size()) std::abort();
        if (p.material >= static_cast<int>(m.scene.materials.size())) std::abort();
    }
    for (const Material& mat : m.scene.materials)
        for (const TextureBinding& b : mat.channels)
            if (b.image >= static_cast<int>(m.images.size())) std::abort();
    if (m.scene.image_sizes.size() != m.images.size()) std::abort();
    return 0;
}
