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

// Reads the header of every used image into scene.image_sizes (and image_names). A used image
// that is missing or unreadable is an error naming it.
std::string finish_images(const std::string& model_name, Model* model, const LoadLimits& limits);

// TRIANGLES (4), TRIANGLE_STRIP (5) or TRIANGLE_FAN (6) index lists to a triangle list.
void triangles_from(int mode, const std::vector<std::uint32_t>& raw,
                    std::vector<std::uint32_t>* out);

std::string first_line(const std::string& text);

}  // namespace texstitch::io
