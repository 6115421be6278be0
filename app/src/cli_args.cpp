#include "cli_args.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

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
                 [--projection box|wrap]  bake one stitch without a project file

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
  --projection box|wrap  box (default): straight along the box's -Z, as the paper; wrap: the
                         detail follows the surface like a sticker from the point the box's
                         centre aims at (facing and occlusion then do not apply)

exit codes:
  0  baked (warnings, if any, on standard error)
  1  an output could not be written
  2  bad command line, or an output folder that would overwrite sources
  3  a model, image or project file is missing, malformed or invalid
)";
}

namespace {

// Exactly `n` comma-separated finite numbers.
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

bool parse_padding(const std::string& v, int* padding) {
    if (v == "fill") {
        *padding = kPaddingFill;
        return true;
    }
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n < 0 || n > 65535) return false;
    *padding = static_cast<int>(n);
    return true;
}

// `--map KIND=IMAGE`: a kind other than auto and a non-empty image.
bool parse_map(const std::string& v, io::ProjectMap* m) {
    const std::size_t eq = v.find('=');
    if (eq == std::string::npos || !parse_map_kind(v.substr(0, eq), &m->kind) ||
        m->kind == MapKind::Auto || eq + 1 >= v.size())
        return false;
    m->image = v.substr(eq + 1);
    return true;
}

// An option of `bake` that takes no value.
struct BakeFlag {
    const char* name;
    void (*apply)(BakeArgs*);
};

// An option of `bake` that takes the next argument as its value. `apply` stores a valid value
// and returns false for a bad one; a missing or bad value is the usage error `error`.
struct BakeOption {
    const char* name;
    const char* alias;  // nullptr: none
    const char* error;
    bool (*apply)(const std::string& value, BakeArgs*);
};

StitchOptions& stitch_options(BakeArgs* a) {
    return a->single.stitch.options;
}

const BakeFlag kBakeFlags[] = {
    {"--json", [](BakeArgs* a) { a->json = true; }},
    {"--allow-source-dir", [](BakeArgs* a) { a->options.allow_source_dir = true; }},
    {"--no-facing", [](BakeArgs* a) { stitch_options(a).facing = false; }},
    {"--no-occlusion", [](BakeArgs* a) { stitch_options(a).occlusion = false; }},
};

const BakeOption kBakeOptions[] = {
    {"-o", "--out", "-o needs a folder",
     [](const std::string& v, BakeArgs* a) {
         a->out_dir = v;
         return true;
     }},
    {"--gltf", nullptr, "--gltf needs an OUT.gltf or OUT.glb",
     [](const std::string& v, BakeArgs* a) {
         a->options.gltf_out = v;
         return true;
     }},
    {"--threads", nullptr, "--threads needs a positive number",
     [](const std::string& v, BakeArgs* a) {
         a->options.threads = std::atoi(v.c_str());
         return a->options.threads > 0;
     }},
    {"--model", nullptr, "--model needs a file",
     [](const std::string& v, BakeArgs* a) {
         a->single_form = true;
         a->single.model = v;
         return true;
     }},
    {"--detail", nullptr, "--detail needs an image file",
     [](const std::string& v, BakeArgs* a) {
         a->single_form = true;
         a->single.detail = v;
         return true;
     }},
    {"--name", nullptr, "--name needs a name",
     [](const std::string& v, BakeArgs* a) {
         a->single.name = v;
         return true;
     }},
    {"--target", nullptr,
     "--target must be baseColor, normal, metallicRoughness, occlusion, emissive or height",
     [](const std::string& v, BakeArgs* a) { return parse_channel(v, &stitch_options(a).target); }},
    {"--kind", nullptr,
     "--kind must be baseColor, normal, height, roughness, metallic, metallicRoughness, "
     "occlusion or emissive",
     [](const std::string& v, BakeArgs* a) {
         return parse_map_kind(v, &stitch_options(a).source);
     }},
    {"--strength", nullptr, "--strength must be a number >= 0",
     [](const std::string& v, BakeArgs* a) {
         float f;
         if (!parse_floats(v, 1, &f) || f < 0.0f) return false;
         stitch_options(a).bump_strength = f;
         return true;
     }},
    {"--normal-convention", nullptr, "--normal-convention must be opengl or directx",
     [](const std::string& v, BakeArgs* a) {
         if (v != "opengl" && v != "directx") return false;
         stitch_options(a).normal_directx = v == "directx";
         return true;
     }},
    {"--map", nullptr, "--map must be KIND=IMAGE, e.g. normal=scar_n.png",
     [](const std::string& v, BakeArgs* a) {
         a->single_form = true;
         io::ProjectMap m;
         if (!parse_map(v, &m)) return false;
         a->single.stitch.maps.push_back(m);
         return true;
     }},
    {"--mask", nullptr, "--mask needs an image file",
     [](const std::string& v, BakeArgs* a) {
         a->single.stitch.mask = v;
         return !v.empty();
     }},
    {"--center", nullptr, "--center must be x,y,z",
     [](const std::string& v, BakeArgs* a) {
         float f[3];
         if (!parse_floats(v, 3, f)) return false;
         a->single.stitch.box.center = {f[0], f[1], f[2]};
         a->single.has_center = true;
         return true;
     }},
    {"--rotation", nullptr, "--rotation must be qx,qy,qz,qw",
     [](const std::string& v, BakeArgs* a) {
         float f[4];
         if (!parse_floats(v, 4, f)) return false;
         a->single.stitch.box.rotation = glm::quat(f[3], f[0], f[1], f[2]);
         return true;
     }},
    {"--size", nullptr, "--size must be w,h,d",
     [](const std::string& v, BakeArgs* a) {
         float f[3];
         if (!parse_floats(v, 3, f)) return false;
         a->single.stitch.box.size = {f[0], f[1], f[2]};
         a->single.has_size = true;
         return true;
     }},
    {"--opacity", nullptr, "--opacity must be a number",
     [](const std::string& v, BakeArgs* a) {
         return parse_floats(v, 1, &stitch_options(a).opacity);
     }},
    {"--blend", nullptr,
     "--blend must be over, replace, multiply, screen, overlay, add, max or min",
     [](const std::string& v, BakeArgs* a) {
         return parse_blend_mode(v, &stitch_options(a).blend);
     }},
    {"--angle-fade", nullptr, "--angle-fade must be START,END in degrees",
     [](const std::string& v, BakeArgs* a) {
         float f[2];
         if (!parse_floats(v, 2, f)) return false;
         stitch_options(a).angle_fade_start = f[0];
         stitch_options(a).angle_fade_end = f[1];
         return true;
     }},
    {"--depth-fade", nullptr, "--depth-fade must be a number",
     [](const std::string& v, BakeArgs* a) {
         return parse_floats(v, 1, &stitch_options(a).depth_fade);
     }},
    {"--projection", nullptr, "--projection must be box or wrap",
     [](const std::string& v, BakeArgs* a) {
         return parse_projection(v, &stitch_options(a).projection);
     }},
    {"--padding", nullptr, "--padding needs a texel count or 'fill'",
     [](const std::string& v, BakeArgs* a) {
         return parse_padding(v, &stitch_options(a).padding);
     }},
};

const BakeFlag* find_flag(const std::string& arg) {
    for (const BakeFlag& f : kBakeFlags) {
        if (arg == f.name) return &f;
    }
    return nullptr;
}

const BakeOption* find_option(const std::string& arg) {
    for (const BakeOption& o : kBakeOptions) {
        if (arg == o.name || (o.alias && arg == o.alias)) return &o;
    }
    return nullptr;
}

// The usage errors that need every argument seen: an output folder, and a complete stitch for
// the single-stitch form (a valid box and options) or a project file.
std::string check_bake_args(const BakeArgs& a) {
    if (a.out_dir.empty()) return "no output folder: add -o OUT_DIR";
    if (!a.single_form) return a.projects.empty() ? "no project file given" : "";
    if (!a.projects.empty()) return "give either a project file or --model/--detail, not both";
    if (a.single.model.empty()) return "--model is missing";
    if (a.single.detail.empty()) return "--detail is missing";
    if (!a.single.has_center) return "--center is missing";
    if (!a.single.has_size) return "--size is missing";
    return validate_layer(a.single.stitch.box, a.single.stitch.options);
}

}  // namespace

std::string parse_bake_args(const std::vector<std::string>& args, BakeArgs* out) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "-h" || a == "--help") {
            out->help = true;
            return {};
        }
        if (const BakeFlag* flag = find_flag(a)) {
            flag->apply(out);
        } else if (const BakeOption* option = find_option(a)) {
            if (i + 1 >= args.size() || !option->apply(args[++i], out)) return option->error;
        } else if (!a.empty() && a[0] == '-') {
            return "unknown option " + a;
        } else if (!out->projects.empty()) {
            return "more than one project given (" + out->projects[0] + ", " + a + ")";
        } else if (!a.empty()) {  // an empty argument names no project
            out->projects.push_back(a);
        }
    }
    return check_bake_args(*out);
}

std::string parse_info_args(const std::vector<std::string>& args, InfoArgs* out) {
    for (const std::string& a : args) {
        if (a == "--json") {
            out->json = true;
        } else if (a == "-h" || a == "--help") {
            out->help = true;
            return {};
        } else if (!a.empty() && a[0] == '-') {
            return "unknown option " + a;
        } else {
            out->model = a;
        }
    }
    if (out->model.empty()) return "no model given";
    return {};
}

}  // namespace texstitch::app
