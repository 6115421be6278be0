// libFuzzer: the image path. The first byte picks the format the rest is read as (by the name's
// extension, as for an embedded glTF image); a decoded image must be well formed and prepare as a
// detail of every kind without trouble.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "texstitch/io/image_io.h"
#include "texstitch/stitch.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace texstitch;
    if (size < 1) return 0;
    static const char* names[] = {"f.png", "f.jpg", "f.tga", "f.bmp", "f.tif", "f.exr", "f.hdr"};
    const std::string name = names[data[0] % 7];
    const std::vector<std::uint8_t> bytes(data + 1, data + size);
    io::ImageLimits limits;
    limits.max_dimension = 1024;
    limits.max_pixels = 1024ull * 1024ull;
    Image img;
    io::ImageFileInfo info;
    const std::string e = io::read_image(bytes, name, &img, &info, limits);
    if (!e.empty()) {
        if (e.find('\n') != std::string::npos) std::abort();
        return 0;
    }
    if (!validate_image(img).empty()) std::abort();
    DetailPrepare how;
    DetailPyramid pyramid;
    for (DetailValues v : {DetailValues::Colour, DetailValues::Data, DetailValues::Normals}) {
        how.values = v;
        how.from_height = v == DetailValues::Normals && (data[0] & 8);
        how.mask = (data[0] & 16) ? &img : nullptr;
        if (!prepare_detail(img, how, &pyramid).empty()) std::abort();
    }
    return 0;
}
