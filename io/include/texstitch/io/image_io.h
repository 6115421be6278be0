// texstitch io: reading and writing images through OpenImageIO.
//
// An image keeps what it came with: format, bit depth (8, 16, half or float), channel count and
// colour encoding are remembered in ImageFileInfo and written back the same way.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "texstitch/types.h"

namespace texstitch::io {

struct ImageFileInfo {
    std::string format;     // OpenImageIO format name: "png", "jpeg", "targa", "tiff", "openexr"
    std::string extension;  // ".png", ...
    std::string
        file_type;  // OpenImageIO type of the file's pixels: "uint8", "uint16", "half", "float"
    std::string colour_space;  // as the file said it ("sRGB", "Linear", "Gamma2.2", or "")
    int width = 0, height = 0, channels = 0;
};

struct ImageLimits {
    int max_dimension = 16384;
    std::uint64_t max_pixels = 16384ull * 16384ull;
};

// Reads only the header. `hint_name` (for in-memory images) picks the format by its extension.
std::string read_image_info(const std::string& path, ImageFileInfo* info);
std::string read_image_info(const std::vector<std::uint8_t>& bytes, const std::string& hint_name,
                            ImageFileInfo* info);

// Decodes an image. Colour encoding: sRGB unless the file says linear (or holds float data).
std::string read_image(const std::string& path, Image* out, ImageFileInfo* info,
                       const ImageLimits& limits = {});
std::string read_image(const std::vector<std::uint8_t>& bytes, const std::string& hint_name,
                       Image* out, ImageFileInfo* info, const ImageLimits& limits = {});

// Encodes `image` in memory as `path` would hold it, like `like` (format from path's extension,
// pixel type, colour space). Writes nothing.
std::string encode_image(const std::string& path, const Image& image, const ImageFileInfo& like,
                         std::vector<std::uint8_t>* bytes);

// Writes `image` to `path` like `like`: encode_image, then write_file_atomic (files.h), so `path`
// is never left partial, and a previous file there stays intact if anything fails.
std::string write_image_atomic(const std::string& path, const Image& image,
                               const ImageFileInfo& like);

}  // namespace texstitch::io
