// libFuzzer: the image path, one target per decoder family (FUZZ_IMAGE_NAMES, set by
// tests/fuzz/CMakeLists.txt: "f.png", "f.jpg", "f.tif", "f.exr", or "f.tga f.bmp f.hdr" for the
// small ones). With more than one name, the first byte picks the name the rest is read as (by
// its extension, as for an embedded glTF image). Images are limited to 128 x 128, so every input
// runs in well under a millisecond and a campaign reaches 10^5 executions in minutes. A decoded
// image must be well formed and prepare as a detail of every kind without trouble.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "texstitch/io/image_io.h"
#include "texstitch/stitch.h"

namespace {

std::vector<std::string> names() {
    std::vector<std::string> out;
    const char* s = FUZZ_IMAGE_NAMES;
    while (*s) {
        const char* e = std::strchr(s, ' ');
        out.emplace_back(s, e ? static_cast<std::size_t>(e - s) : std::strlen(s));
        if (!e) break;
        s = e + 1;
    }
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace texstitch;
    static const std::vector<std::string> kNames = names();
    if (size < 1) return 0;
    const std::string& name = kNames[data[0] % kNames.size()];
    const std::uint8_t flags = data[0];
    const std::vector<std::uint8_t> bytes(data + 1, data + size);
    io::ImageLimits limits;
    limits.max_dimension = 128;
    limits.max_pixels = 128ull * 128ull;
    Image img;
    io::ImageFileInfo info;
    const std::string e = io::read_image(bytes, name, &img, &info, limits);
    if (!e.empty()) {
        if (e.find('\n') != std::string::npos) std::abort();
        return 0;
    }
    if (!validate_image(img).empty()) std::abort();
    if (img.width > 128 || img.height > 128) std::abort();
    DetailPrepare how;
    DetailPyramid pyramid;
    for (DetailValues v : {DetailValues::Colour, DetailValues::Data, DetailValues::Normals}) {
        how.values = v;
        how.from_height = v == DetailValues::Normals && (flags & 8);
        how.mask = (flags & 16) ? &img : nullptr;
        if (!prepare_detail(img, how, &pyramid).empty()) std::abort();
    }
    return 0;
}
