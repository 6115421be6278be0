#include "cli_print.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

using nlohmann::json;

namespace texstitch::app {

namespace {

json warning_json(const Warning& w) {
    json j;
    j["kind"] = warning_kind_name(w.kind);
    j["message"] = w.message;
    if (w.image >= 0) j["image"] = w.image;
    const bool wrap = w.kind == WarningKind::WrapFolded || w.kind == WarningKind::WrapDisconnected;
    if (w.kind == WarningKind::SharedTexels || wrap) {
        j["faces"] = w.face_count;
        if (!wrap) j["texels"] = w.texel_count;
        j["where"] = {w.where.x, w.where.y, w.where.z};
        j["boundsMin"] = {w.where_min.x, w.where_min.y, w.where_min.z};
        j["boundsMax"] = {w.where_max.x, w.where_max.y, w.where_max.z};
    }
    if (w.kind == WarningKind::LowTexelDensity) j["factor"] = w.factor;
    return j;
}

// One `stitches` entry: report.stitches[i] with its stitch's name and its layer's options.
json stitch_json(const BakeResult& result, std::size_t i) {
    const StitchReport& r = result.report.stitches[i];
    const StitchOptions& o = result.layer_options[i];
    json s;
    s["name"] = result.stitch_names[i];
    s["target"] = channel_name(o.target);
    s["kind"] = map_kind_name(resolve_map_kind(o.source, o.target));
    s["facesSelected"] = r.faces_selected;
    s["facesFacing"] = r.faces_facing;
    s["texelsWritten"] = r.texels_written;
    s["images"] = json::array();
    for (const ImageReport& ir : r.images) {
        s["images"].push_back(
            {{"image", result.model.images[static_cast<std::size_t>(ir.image)].name},
             {"facesStamped", ir.faces_stamped},
             {"texelsWritten", ir.texels_written}});
    }
    s["warnings"] = json::array();
    for (const Warning& w : r.warnings) s["warnings"].push_back(warning_json(w));
    return s;
}

json bake_summary_json(const BakeResult& result) {
    json j;
    j["ok"] = true;
    j["model"] = result.model.path;
    j["texelsPadded"] = result.report.texels_padded;
    j["stitches"] = json::array();
    for (std::size_t i = 0; i < result.report.stitches.size(); ++i)
        j["stitches"].push_back(stitch_json(result, i));
    j["outputs"] = json::array();
    for (const BakeOutput& o : result.outputs) {
        j["outputs"].push_back(
            {{"image", result.model.images[static_cast<std::size_t>(o.image)].name},
             {"path", o.path}});
    }
    if (!result.gltf_written.empty()) j["gltf"] = result.gltf_written;
    j["warnings"] = result.warnings;
    return j;
}

// Scene-space bounds of every vertex.
void model_bounds(const io::Model& model, glm::vec3* lo, glm::vec3* hi) {
    *lo = glm::vec3(1e30f);
    *hi = glm::vec3(-1e30f);
    for (const Primitive& p : model.scene.primitives) {
        for (const glm::vec3& v : p.positions) {
            *lo = glm::min(*lo, v);
            *hi = glm::max(*hi, v);
        }
    }
}

std::size_t triangle_count(const io::Model& model) {
    std::size_t triangles = 0;
    for (const Primitive& p : model.scene.primitives) triangles += p.indices.size() / 3;
    return triangles;
}

json model_info_json(const std::string& path, const io::Model& model) {
    glm::vec3 lo, hi;
    model_bounds(model, &lo, &hi);
    json j;
    j["model"] = path;
    j["triangles"] = triangle_count(model);
    j["primitives"] = model.scene.primitives.size();
    j["boundsMin"] = {lo.x, lo.y, lo.z};
    j["boundsMax"] = {hi.x, hi.y, hi.z};
    j["images"] = json::array();
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        const ImageSize s = model.scene.image_sizes[i];
        j["images"].push_back({{"name", model.images[i].name},
                               {"width", s.width},
                               {"height", s.height},
                               {"embedded", model.images[i].path.empty()}});
    }
    j["materials"] = json::array();
    for (const Material& m : model.scene.materials) {
        json mj;
        mj["name"] = m.name;
        for (int c = 0; c < kChannelCount; ++c) {
            const int image = m.channels[static_cast<std::size_t>(c)].image;
            if (image >= 0)
                mj[channel_name(static_cast<Channel>(c))] =
                    model.images[static_cast<std::size_t>(image)].name;
        }
        j["materials"].push_back(mj);
    }
    return j;
}

}  // namespace

void print_bake_result(const BakeResult& result, bool as_json) {
    if (as_json) std::cout << bake_summary_json(result).dump(2) << "\n";
    for (const std::string& w : result.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const StackReport& report = result.report;
    for (std::size_t i = 0; i < report.stitches.size(); ++i) {
        const StitchReport& r = report.stitches[i];
        const char* name = result.stitch_names[i].c_str();
        if (!as_json) {
            std::fprintf(stderr, "stitch '%s': %zu faces selected, %zu texels written\n", name,
                         r.faces_selected, r.texels_written);
        }
        for (const Warning& w : r.warnings)
            std::fprintf(stderr, "warning: stitch '%s': %s\n", name, w.message.c_str());
    }
    if (as_json) return;
    for (const BakeOutput& o : result.outputs) std::fprintf(stderr, "wrote %s\n", o.path.c_str());
    if (!result.gltf_written.empty())
        std::fprintf(stderr, "wrote %s\n", result.gltf_written.c_str());
    if (result.outputs.empty()) std::fprintf(stderr, "no texture changed; nothing written\n");
}

void print_bake_error(const std::string& error, ExitCode code, bool as_json) {
    if (as_json) {
        nlohmann::json j;
        j["ok"] = false;
        j["error"] = error;
        j["exitCode"] = static_cast<int>(code);
        std::cout << j.dump(2) << "\n";
    }
    std::fprintf(stderr, "texstitch bake: %s\n", error.c_str());
}

void print_model_info(const std::string& path, const io::Model& model, bool as_json) {
    if (as_json) {
        std::cout << model_info_json(path, model).dump(2) << "\n";
        return;
    }
    glm::vec3 lo, hi;
    model_bounds(model, &lo, &hi);
    std::printf("%s: %zu triangles in %zu primitives\n", path.c_str(), triangle_count(model),
                model.scene.primitives.size());
    std::printf("bounds: (%g, %g, %g) to (%g, %g, %g)\n", static_cast<double>(lo.x),
                static_cast<double>(lo.y), static_cast<double>(lo.z), static_cast<double>(hi.x),
                static_cast<double>(hi.y), static_cast<double>(hi.z));
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        const ImageSize s = model.scene.image_sizes[i];
        std::printf("image %zu: %s %dx%d%s\n", i, model.images[i].name.c_str(), s.width, s.height,
                    model.images[i].path.empty() ? " (embedded)" : "");
    }
    for (const std::string& w : model.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

}  // namespace texstitch::app
