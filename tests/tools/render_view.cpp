// Developer tool: renders a model's base colour (unlit, orthographic) from a box frame, optionally
// with stitched textures from a bake folder, so a person can look at what a stitch did.
//   render_view MODEL --center x,y,z --size w,h,d [--rotation qx,qy,qz,qw] [--textures DIR]
//               [--res N] [--channel C] -o OUT.png
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "support/cpu_render.h"
#include "texstitch/io/image_io.h"
#include "texstitch/io/model.h"

using namespace texstitch;

static bool floats(const char* s, int n, float* out) {
    std::stringstream ss(s);
    std::string part;
    int i = 0;
    while (std::getline(ss, part, ',') && i < n) out[i++] = std::strtof(part.c_str(), nullptr);
    return i == n;
}

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr,
                     "usage: render_view MODEL --center x,y,z --size w,h,d [--rotation q] "
                     "[--textures DIR] [--res N] -o OUT.png\n");
        return 2;
    }
    std::string model_path = argv[1], textures, out = "view.png";
    test::OrthoView view;
    int res = 512;
    Channel channel = Channel::BaseColor;
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        float f[4];
        if (a == "--center" && floats(argv[i + 1], 3, f))
            view.frame.center = {f[0], f[1], f[2]};
        else if (a == "--size" && floats(argv[i + 1], 3, f))
            view.frame.size = {f[0], f[1], f[2]};
        else if (a == "--rotation" && floats(argv[i + 1], 4, f))
            view.frame.rotation = glm::quat(f[3], f[0], f[1], f[2]);
        else if (a == "--textures")
            textures = argv[i + 1];
        else if (a == "--res")
            res = std::atoi(argv[i + 1]);
        else if (a == "--channel")
            parse_channel(argv[i + 1], &channel);
        else if (a == "-o")
            out = argv[i + 1];
    }
    io::Model model;
    std::string err = io::load_model(model_path, &model);
    if (!err.empty()) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 3;
    }
    std::vector<Image> images(model.images.size());
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        if (!model.images[i].used) continue;
        io::ImageFileInfo info;
        const std::string baked =
            textures.empty() ? ""
                             : (std::filesystem::path(textures) / model.images[i].name).string();
        if (!baked.empty() && std::filesystem::exists(baked))
            err = io::read_image(baked, &images[i], &info);
        else if (!model.images[i].path.empty())
            err = io::read_image(model.images[i].path, &images[i], &info);
        else
            err = io::read_image(model.images[i].embedded, model.images[i].name, &images[i], &info);
        if (!err.empty()) {
            std::fprintf(stderr, "%s\n", err.c_str());
            return 3;
        }
    }
    view.width = res;
    view.height = static_cast<int>(std::lround(res * view.frame.size.y / view.frame.size.x));
    const test::Render r = test::render_ortho(model.scene, images, channel, view);
    io::ImageFileInfo like;
    like.file_type = "uint8";
    err = io::write_image_atomic(out, r.colour, like);
    if (!err.empty()) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 1;
    }
    return 0;
}
