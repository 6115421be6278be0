#include "cli.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "bake.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace texstitch::app {

std::string usage_text() {
    return R"(texstitch - stitch details into a model's existing textures

usage:
  texstitch [MODEL | PROJECT.json]        open the editor
  texstitch --screenshot OUT.png [--size WxH] [--view YAW,PITCH] [--zoom F] [--select N]
                         [--boxes all|selected|none] [MODEL | PROJECT]
                                          render the editor offscreen (no display needed)
  texstitch bake PROJECT.json -o OUT_DIR [--gltf OUT.gltf|OUT.glb]
                                          bake a project's stitches
  texstitch info MODEL [--json]           bounds, meshes and textures of a model
  texstitch bake --model M --detail D --center x,y,z --size w,h,d -o OUT_DIR
                 [--rotation qx,qy,qz,qw] [--target CHANNEL] [--no-facing] [--no-occlusion]
                 [--opacity F] [--blend MODE] [--angle-fade START,END] [--depth-fade F]
                 [--padding N|fill] [--name NAME] [--kind KIND] [--strength S]
                 [--normal-convention opengl|directx] [--map KIND=IMAGE]... [--mask IMAGE]
                                          bake one stitch without a project file

bake options:
  -o, --out DIR          folder for the stitched textures (created if missing); each changed
                         texture is written under its original file name
  --gltf OUT.gltf|.glb   also write a copy of the model that references the stitched textures
                         and differs from the source in nothing else
  --json                 print a machine-readable summary on standard output
  --allow-source-dir     allow OUT_DIR to be a folder that holds source files
  --threads N            worker threads (default: all cores)
  CHANNEL                baseColor (default), normal, metallicRoughness, occlusion, emissive,
                         height
  MODE                   over (default; also: replace), multiply, screen, overlay, add, max, min
  KIND                   what an image holds: baseColor, normal, height, roughness, metallic,
                         metallicRoughness, occlusion, emissive (--kind: the --detail image;
                         default: what --target holds)
  --strength S           a height image stamped into a normal map: white stands S percent of
                         the stitch's width above black (default 1)
  --map KIND=IMAGE       one more map of the same stitch, landing in the channel KIND names
                         (a height map: the height texture, and the normal map as relief)
  --mask IMAGE           coverage for every map: its alpha, or its grey when it has none

exit codes:
  0  baked (warnings, if any, on standard error)
  1  an output could not be written
  2  bad command line, or an output folder that would overwrite sources
  3  a model, image or project file is missing, malformed or invalid
)";
}

namespace {

int usage_error(const std::string& message) {
    std::fprintf(stderr, "texstitch bake: %s (see texstitch bake --help)\n", message.c_str());
    return kExitUsage;
}

bool parse_floats(const std::string& text, std::size_t n, float* out) {
    std::stringstream ss(text);
    std::string part;
    std::size_t i = 0;
    while (std::getline(ss, part, ',')) {
        if (i >= n) return false;
        char* end = nullptr;
        const float v = std::strtof(part.c_str(), &end);
        if (part.empty() || *end != '\0' || !std::isfinite(v)) return false;
        out[i++] = v;
    }
    return i == n;
}

json warning_json(const Warning& w) {
    json j;
    j["kind"] = warning_kind_name(w.kind);
    j["message"] = w.message;
    if (w.image >= 0) j["image"] = w.image;
    if (w.kind == WarningKind::SharedTexels) {
        j["faces"] = w.face_count;
        j["texels"] = w.texel_count;
        j["where"] = {w.where.x, w.where.y, w.where.z};
        j["boundsMin"] = {w.where_min.x, w.where_min.y, w.where_min.z};
        j["boundsMax"] = {w.where_max.x, w.where_max.y, w.where_max.z};
    }
    if (w.kind == WarningKind::LowTexelDensity) j["factor"] = w.factor;
    return j;
}

}  // namespace

int run_bake_command(const std::vector<std::string>& args) {
    std::string project_path, out_dir;
    bool as_json = false;
    BakeOptions options;
    // Single-stitch mode.
    std::string model, detail, name = "stitch";
    io::ProjectStitch single;
    bool have_center = false, have_size = false, single_mode = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](std::string* out) {
            if (i + 1 >= args.size()) return false;
            *out = args[++i];
            return true;
        };
        std::string v;
        if (a == "-h" || a == "--help") {
            std::fputs(usage_text().c_str(), stdout);
            return kExitOk;
        } else if (a == "-o" || a == "--out") {
            if (!value(&out_dir)) return usage_error("-o needs a folder");
        } else if (a == "--gltf") {
            if (!value(&options.gltf_out))
                return usage_error("--gltf needs an OUT.gltf or OUT.glb");
        } else if (a == "--json") {
            as_json = true;
        } else if (a == "--allow-source-dir") {
            options.allow_source_dir = true;
        } else if (a == "--threads") {
            if (!value(&v) || std::atoi(v.c_str()) <= 0)
                return usage_error("--threads needs a positive number");
            options.threads = std::atoi(v.c_str());
        } else if (a == "--model") {
            single_mode = true;
            if (!value(&model)) return usage_error("--model needs a file");
        } else if (a == "--detail") {
            single_mode = true;
            if (!value(&detail)) return usage_error("--detail needs an image file");
        } else if (a == "--name") {
            if (!value(&name)) return usage_error("--name needs a name");
        } else if (a == "--target") {
            if (!value(&v) || !parse_channel(v, &single.options.target)) {
                return usage_error(
                    "--target must be baseColor, normal, metallicRoughness, occlusion, emissive "
                    "or height");
            }
        } else if (a == "--kind") {
            if (!value(&v) || !parse_map_kind(v, &single.options.source))
                return usage_error(
                    "--kind must be baseColor, normal, height, roughness, metallic, "
                    "metallicRoughness, occlusion or emissive");
        } else if (a == "--strength") {
            float f;
            if (!value(&v) || !parse_floats(v, 1, &f) || f < 0.0f)
                return usage_error("--strength must be a number >= 0");
            single.options.bump_strength = f;
        } else if (a == "--normal-convention") {
            if (!value(&v) || (v != "opengl" && v != "directx"))
                return usage_error("--normal-convention must be opengl or directx");
            single.options.normal_directx = v == "directx";
        } else if (a == "--map") {
            single_mode = true;
            io::ProjectMap m;
            const std::size_t eq = value(&v) ? v.find('=') : std::string::npos;
            if (eq == std::string::npos || !parse_map_kind(v.substr(0, eq), &m.kind) ||
                m.kind == MapKind::Auto || eq + 1 >= v.size())
                return usage_error("--map must be KIND=IMAGE, e.g. normal=scar_n.png");
            m.image = fs::absolute(v.substr(eq + 1)).lexically_normal().string();
            single.maps.push_back(m);
        } else if (a == "--mask") {
            std::string mask;
            if (!value(&mask) || mask.empty()) return usage_error("--mask needs an image file");
            single.mask = fs::absolute(mask).lexically_normal().string();
        } else if (a == "--center") {
            float f[3];
            if (!value(&v) || !parse_floats(v, 3, f)) return usage_error("--center must be x,y,z");
            single.box.center = {f[0], f[1], f[2]};
            have_center = true;
        } else if (a == "--rotation") {
            float f[4];
            if (!value(&v) || !parse_floats(v, 4, f))
                return usage_error("--rotation must be qx,qy,qz,qw");
            single.box.rotation = glm::quat(f[3], f[0], f[1], f[2]);
        } else if (a == "--size") {
            float f[3];
            if (!value(&v) || !parse_floats(v, 3, f)) return usage_error("--size must be w,h,d");
            single.box.size = {f[0], f[1], f[2]};
            have_size = true;
        } else if (a == "--no-facing") {
            single.options.facing = false;
        } else if (a == "--no-occlusion") {
            single.options.occlusion = false;
        } else if (a == "--opacity") {
            float f;
            if (!value(&v) || !parse_floats(v, 1, &f))
                return usage_error("--opacity must be a number");
            single.options.opacity = f;
        } else if (a == "--blend") {
            if (!value(&v) || !parse_blend_mode(v, &single.options.blend)) {
                return usage_error(
                    "--blend must be over, replace, multiply, screen, overlay, add, max or min");
            }
        } else if (a == "--angle-fade") {
            float f[2];
            if (!value(&v) || !parse_floats(v, 2, f))
                return usage_error("--angle-fade must be START,END in degrees");
            single.options.angle_fade_start = f[0];
            single.options.angle_fade_end = f[1];
        } else if (a == "--depth-fade") {
            float f;
            if (!value(&v) || !parse_floats(v, 1, &f))
                return usage_error("--depth-fade must be a number");
            single.options.depth_fade = f;
        } else if (a == "--padding") {
            if (!value(&v)) return usage_error("--padding needs a texel count or 'fill'");
            if (v == "fill") {
                single.options.padding = kPaddingFill;
            } else {
                char* end = nullptr;
                const long n = std::strtol(v.c_str(), &end, 10);
                if (v.empty() || *end != '\0' || n < 0 || n > 65535)
                    return usage_error("--padding needs a texel count or 'fill'");
                single.options.padding = static_cast<int>(n);
            }
        } else if (!a.empty() && a[0] == '-') {
            return usage_error("unknown option " + a);
        } else if (project_path.empty()) {
            project_path = a;
        } else {
            return usage_error("more than one project given (" + project_path + ", " + a + ")");
        }
    }
    if (out_dir.empty()) return usage_error("no output folder: add -o OUT_DIR");

    io::Project project;
    std::vector<std::string> warnings;
    if (single_mode) {
        if (!project_path.empty())
            return usage_error("give either a project file or --model/--detail, not both");
        if (model.empty()) return usage_error("--model is missing");
        if (detail.empty()) return usage_error("--detail is missing");
        if (!have_center) return usage_error("--center is missing");
        if (!have_size) return usage_error("--size is missing");
        const std::string problem = validate_layer(single.box, single.options);
        if (!problem.empty()) return usage_error(problem);
        project.directory = fs::current_path().string();
        project.model = fs::absolute(model).lexically_normal().string();
        single.detail = fs::absolute(detail).lexically_normal().string();
        single.name = name;
        for (io::ProjectMap& m : single.maps) {  // --strength and --normal-convention: every map
            m.strength = single.options.bump_strength;
            m.directx = single.options.normal_directx;
        }
        project.stitches.push_back(single);
    } else {
        if (project_path.empty()) return usage_error("no project file given");
        const std::string err = io::load_project(project_path, &project, &warnings);
        if (!err.empty()) {
            std::fprintf(stderr, "texstitch bake: %s\n", err.c_str());
            return kExitBadInput;
        }
    }

    options.out_dir = out_dir;
    BakeResult result;
    result.warnings = warnings;
    ExitCode code = kExitOk;
    const std::string err = bake(project, options, &result, &code);
    if (!err.empty()) {
        if (as_json) {
            json j;
            j["ok"] = false;
            j["error"] = err;
            j["exitCode"] = static_cast<int>(code);
            std::cout << j.dump(2) << "\n";
        }
        std::fprintf(stderr, "texstitch bake: %s\n", err.c_str());
        return code;
    }

    const StackReport& report = result.report;
    if (as_json) {
        json j;
        j["ok"] = true;
        j["model"] = result.model.path;
        j["texelsPadded"] = report.texels_padded;
        j["stitches"] = json::array();
        for (std::size_t i = 0; i < report.stitches.size(); ++i) {
            const StitchReport& r = report.stitches[i];
            json s;
            s["name"] = result.stitch_names[i];
            const StitchOptions& o = result.layer_options[i];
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
            j["stitches"].push_back(s);
        }
        j["outputs"] = json::array();
        for (const BakeOutput& o : result.outputs) {
            j["outputs"].push_back(
                {{"image", result.model.images[static_cast<std::size_t>(o.image)].name},
                 {"path", o.path}});
        }
        if (!result.gltf_written.empty()) j["gltf"] = result.gltf_written;
        j["warnings"] = result.warnings;
        std::cout << j.dump(2) << "\n";
    }
    for (const std::string& w : result.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (std::size_t i = 0; i < report.stitches.size(); ++i) {
        const StitchReport& r = report.stitches[i];
        if (!as_json) {
            std::fprintf(stderr, "stitch '%s': %zu faces selected, %zu texels written\n",
                         result.stitch_names[i].c_str(), r.faces_selected, r.texels_written);
        }
        for (const Warning& w : r.warnings) {
            std::fprintf(stderr, "warning: stitch '%s': %s\n", result.stitch_names[i].c_str(),
                         w.message.c_str());
        }
    }
    if (!as_json) {
        for (const BakeOutput& o : result.outputs)
            std::fprintf(stderr, "wrote %s\n", o.path.c_str());
        if (!as_json && !result.gltf_written.empty())
            std::fprintf(stderr, "wrote %s\n", result.gltf_written.c_str());
        if (result.outputs.empty()) std::fprintf(stderr, "no texture changed; nothing written\n");
    }
    return kExitOk;
}

int run_info_command(const std::vector<std::string>& args) {
    std::string path;
    bool as_json = false;
    for (const std::string& a : args) {
        if (a == "--json")
            as_json = true;
        else if (a == "-h" || a == "--help") {
            std::fputs(usage_text().c_str(), stdout);
            return kExitOk;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "texstitch info: unknown option %s\n", a.c_str());
            return kExitUsage;
        } else
            path = a;
    }
    if (path.empty()) {
        std::fprintf(stderr, "texstitch info: no model given\n");
        return kExitUsage;
    }
    io::Model model;
    const std::string err = io::load_model(path, &model);
    if (!err.empty()) {
        std::fprintf(stderr, "texstitch info: %s\n", err.c_str());
        return kExitBadInput;
    }
    glm::vec3 lo(1e30f), hi(-1e30f);
    std::size_t triangles = 0;
    for (const Primitive& p : model.scene.primitives) {
        for (const glm::vec3& v : p.positions) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
        triangles += p.indices.size() / 3;
    }
    json j;
    j["model"] = path;
    j["triangles"] = triangles;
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
    if (as_json) {
        std::cout << j.dump(2) << "\n";
        return kExitOk;
    }
    std::printf("%s: %zu triangles in %zu primitives\n", path.c_str(), triangles,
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
    return kExitOk;
}

}  // namespace texstitch::app
