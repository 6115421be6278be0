// texstitch io: a copy of a glTF model that differs from its source only in the images it
// references, for the pipeline to take back unchanged otherwise (docs/round-trip.md).
//
// The source's JSON is edited, never rebuilt: every node, mesh, accessor, buffer view, skin,
// animation, morph target, extension and extra stays as the file had it, and every buffer byte is
// kept. Only the `images` entries of stitched textures change:
//   OUT.gltf  a stitched image is referenced by a relative `uri` to its new file. Buffers and the
//             images left alone are copied beside OUT.gltf under the same relative uri (or, for a
//             uri that leaves the model's folder, under their file name, with the uri rewritten);
//             data: URIs stay inline. A GLB source's binary chunk becomes OUT.bin.
//   OUT.glb   from a GLB source, each stitched image is appended to the binary chunk (4-byte
//             aligned) behind a new buffer view; the chunk's first bytes are the source's, byte
//             for byte, and only buffers[0].byteLength grows. From a .gltf source, the JSON is
//             packed as a GLB with its buffers and images left as external files, as above.
#pragma once

#include <map>
#include <string>

namespace texstitch::io {

// Writes the copy of the glTF or GLB model at `source` to `out` (.gltf or .glb by its
// extension); `stitched` maps an image index to the file holding its stitched pixels (already
// written, in the image's own format). Every file is written atomically. Returns "" or a one-line
// error naming the file.
std::string write_gltf_copy(const std::string& source, const std::string& out,
                            const std::map<int, std::string>& stitched);

}  // namespace texstitch::io
