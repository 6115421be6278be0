#include "texstitch/io/model.h"

#include <filesystem>

#include "loader_common.h"
#include "texstitch/io/files.h"
#include "texstitch/io/image_io.h"
#include "texstitch/tangents.h"

namespace texstitch::io {

std::string first_line(const std::string& text) {
    std::string s = text;
    while (!s.empty() && (s.front() == '\n' || s.front() == ' ')) s.erase(s.begin());
    const std::size_t nl = s.find('\n');
    if (nl != std::string::npos) s.resize(nl);
    return s;
}

void triangles_from(int mode, const std::vector<std::uint32_t>& raw,
                    std::vector<std::uint32_t>* out) {
    out->clear();
    if (mode == 5) {  // strip
        for (std::size_t i = 2; i < raw.size(); ++i) {
            if (i % 2 == 0)
                out->insert(out->end(), {raw[i - 2], raw[i - 1], raw[i]});
            else
                out->insert(out->end(), {raw[i - 1], raw[i - 2], raw[i]});
        }
    } else if (mode == 6) {  // fan
        for (std::size_t i = 2; i < raw.size(); ++i)
            out->insert(out->end(), {raw[0], raw[i - 1], raw[i]});
    } else {
        out->assign(raw.begin(),
                    raw.begin() + static_cast<std::ptrdiff_t>(raw.size() - raw.size() % 3));
    }
}

std::string finish_images(const std::string& model_name, Model* model, const LoadLimits& limits) {
    std::string udim = expand_udim_sets(model_name, model);
    if (!udim.empty()) return udim;
    Scene& scene = model->scene;
    scene.image_sizes.assign(model->images.size(), ImageSize{});
    scene.image_names.clear();
    for (std::size_t i = 0; i < model->images.size(); ++i) {
        ModelImage& mi = model->images[i];
        scene.image_names.push_back(mi.name);
        if (!mi.used) continue;
        ImageFileInfo info;
        std::string err;
        if (!mi.path.empty()) {
            err = read_image_info(mi.path, &info);
        } else if (!mi.embedded.empty()) {
            err = read_image_info(mi.embedded, mi.name, &info);
        } else {
            err = mi.name + ": the image's data is missing";
        }
        if (!err.empty()) return model_name + ": texture " + err;
        if (info.width <= 0 || info.height <= 0 || info.width > limits.max_image_dimension ||
            info.height > limits.max_image_dimension) {
            return model_name + ": texture " + mi.name + " is " + std::to_string(info.width) + "x" +
                   std::to_string(info.height) + ", outside the 1.." +
                   std::to_string(limits.max_image_dimension) + " pixel size limit";
        }
        scene.image_sizes[i] = {info.width, info.height};
    }
    // Tangents for every normal-mapped primitive the file gave none for (glTF asks for
    // MikkTSpace then), so the stitch and the viewport use one frame.
    for (Primitive& prim : scene.primitives) {
        if (!prim.corner_tangents.empty() || prim.material < 0 ||
            prim.material >= static_cast<int>(scene.materials.size()))
            continue;
        const TextureBinding& normal = scene.materials[static_cast<std::size_t>(prim.material)]
                                           .channels[static_cast<int>(Channel::Normal)];
        if (normal.image >= 0) prim.corner_tangents = generate_corner_tangents(prim, normal.uv_set);
    }
    return {};
}

std::string load_model(const std::string& path, Model* out, const LoadLimits& limits) {
    const std::string ext = lower_extension(path);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return path + ": file not found";
    if (ext == ".gltf" || ext == ".glb") return load_gltf(path, out, limits);
    if (ext == ".obj") return load_obj(path, out, limits);
    if (!ext.empty() && assimp_reads(path)) return load_assimp(path, out, limits);
    return path + ": not a model texstitch reads (use .gltf, .glb, .obj, .fbx, .dae, .3ds or another "
                  "format Assimp reads)";
}

std::string read_model_image(const Model& model, std::size_t index, Image* out,
                             ImageFileInfo* info) {
    const ModelImage& mi = model.images[index];
    const std::string err = mi.path.empty() ? read_image(mi.embedded, mi.name, out, info)
                                            : read_image(mi.path, out, info);
    if (!err.empty()) return file_name(model.path) + ": texture " + err;
    const ImageSize declared = model.scene.image_sizes[index];
    if (out->width != declared.width || out->height != declared.height)
        return file_name(model.path) + ": texture " + mi.name +
               " decodes to a different size than its header says";
    return {};
}

}  // namespace texstitch::io
