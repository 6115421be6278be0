// texstitch io: loading models (glTF 2.0 .gltf/.glb, Wavefront OBJ + MTL) into the stitch
// module's Scene, in scene space as docs/stitch-contract.md defines it.
//
// Errors are returned as one line naming the file and the problem ("Duck.glb: accessor 3 reads
// past the end of buffer view 2"); warnings never fail a load.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "texstitch/io/image_io.h"
#include "texstitch/stitch.h"

namespace texstitch::io {

// One image a model references.
struct ModelImage {
    std::string name;       // file name to write a stitched copy under ("Duck_image0.png")
    std::string path;       // absolute path of an external image file; empty if embedded
    std::string mime_type;  // "image/png", "image/jpeg", ... (embedded images)
    std::vector<std::uint8_t> embedded;  // encoded bytes of an embedded image
    bool used = false;                   // some material channel samples it
    // UDIM (docs/formats.md): a texture named with <UDIM>, or skin.1001.png with sibling tiles,
    // is a tile set; each tile is an image of its own, `name` its file ("skin.1002.png"),
    // udim_tile its number (1001 + u + 10 v) and udim_set the set's name ("skin.<UDIM>.png").
    // 0 and "" for an image that is no tile.
    int udim_tile = 0;
    std::string udim_set;
};

struct Model {
    std::string path;  // the model file as given
    Scene scene;       // image_sizes filled from the image headers
    std::vector<ModelImage> images;
    std::vector<std::string> warnings;
};

struct LoadLimits {
    std::uint64_t max_file_bytes = 2ull << 30;  // 2 GiB
    std::uint64_t max_triangles = 50'000'000;
    int max_image_dimension = 16384;
};

// Loads a model by its extension (.gltf, .glb, .obj, or any format Assimp reads: .fbx, .dae,
// .3ds, ...; the content is checked too). Returns ""
// on success or a one-line error; on error *out is left in an unspecified but valid state.
std::string load_model(const std::string& path, Model* out, const LoadLimits& limits = {});

// Decodes image `index` of a loaded model (its file, or its embedded bytes) and checks that it has
// the size its header declared. Returns "" or "MODEL: texture ..." (one line).
std::string read_model_image(const Model& model, std::size_t index, Image* out,
                             ImageFileInfo* info);

}  // namespace texstitch::io
