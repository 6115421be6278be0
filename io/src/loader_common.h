// Internal to io: pieces the glTF and OBJ loaders share.
#pragma once

#include <string>
#include <vector>

#include "texstitch/io/model.h"

namespace texstitch::io {

std::string load_gltf(const std::string& path, Model* out, const LoadLimits& limits);
std::string load_obj(const std::string& path, Model* out, const LoadLimits& limits);
// FBX, Collada, 3DS and the other formats Assimp reads (assimp_loader.cpp).
std::string load_assimp(const std::string& path, Model* out, const LoadLimits& limits);
// Whether Assimp has an importer for the file's extension.
bool assimp_reads(const std::string& path);

// UDIM tile sets (udim.cpp). A texture path names a set when its file name holds <UDIM>, or a
// four-digit tile number 1001..1999 between dots ("skin.1001.png") and at least one sibling with
// another number exists. Returns false for a plain texture.
struct UdimSet {
    std::string pattern;  // the path with <UDIM> where the tile number goes
    std::string name;     // the pattern's file name ("skin.<UDIM>.png")
    std::vector<std::pair<int, std::string>> tiles;  // (tile, path), ascending, at least one
};
bool find_udim_set(const std::string& path, UdimSet* out);
// Marks a model image as the set `set` (the loaders call this for each texture find_udim_set
// accepts): `path` its first tile; expand_udim_sets does the rest.
void mark_udim_set(const UdimSet& set, ModelImage* image);
// Turns every image marked as a set into one image per tile (the set's index becomes its first
// tile, the others are appended) and splits each primitive whose material samples a set into one
// primitive per tile, by the tile of each triangle's UV centroid (1001 + floor(u) + 10 floor(v),
// v up as the files store it), its UVs offset into the tile's 0..1 square, with a copy of the
// material bound to that tile's images. Triangles crossing a tile border and tiles without a file
// are warnings. Returns "" or an error for UVs outside the UDIM range (u 0..10, v 0..100).
std::string expand_udim_sets(const std::string& model_name, Model* model);

// Reads the header of every used image into scene.image_sizes (and image_names). A used image
// that is missing or unreadable is an error naming it.
std::string finish_images(const std::string& model_name, Model* model, const LoadLimits& limits);

// TRIANGLES (4), TRIANGLE_STRIP (5) or TRIANGLE_FAN (6) index lists to a triangle list.
void triangles_from(int mode, const std::vector<std::uint32_t>& raw,
                    std::vector<std::uint32_t>* out);

std::string first_line(const std::string& text);

}  // namespace texstitch::io
