#include "support/scaled_sample.h"

#include <algorithm>
#include <filesystem>

#include "texstitch/io/image_io.h"

namespace fs = std::filesystem;

namespace texstitch::test {

std::string make_scaled_sample(const std::string& dir, int size) {
    const std::string sample = TEXSTITCH_SOURCE_DIR "/resources/samples/cesium-man";
    std::error_code ec;
    fs::create_directories(dir + "/model", ec);
    fs::copy(sample + "/details", dir + "/details", fs::copy_options::recursive, ec);
    for (const char* f : {"/model/CesiumMan.gltf", "/model/CesiumMan_data.bin", "/tattoo.json"})
        fs::copy_file(sample + f, dir + f, fs::copy_options::overwrite_existing, ec);
    if (ec) return "";
    Image src;
    io::ImageFileInfo info;
    if (!io::read_image(sample + "/model/CesiumMan_img0.jpg", &src, &info).empty()) return "";
    Image big = src;
    big.width = big.height = size;
    const std::size_t px = pixel_bytes(src);
    big.pixels.resize(static_cast<std::size_t>(size) * size * px);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const std::size_t s = (static_cast<std::size_t>(y * src.height / size) * src.width +
                                   static_cast<std::size_t>(x * src.width / size)) *
                                  px;
            std::copy_n(&src.pixels[s], px,
                        &big.pixels[(static_cast<std::size_t>(y) * size + x) * px]);
        }
    }
    if (!io::write_image_atomic(dir + "/model/CesiumMan_img0.jpg", big, info).empty()) return "";
    return dir + "/tattoo.json";
}

}  // namespace texstitch::test
