#include "cli_args.h"

#include <cmath>
#include <cstdint>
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
  texstitch bake A.json B.json ... -o OUT_ROOT [--list FILE] [--jobs N] [--memory-budget SIZE]
                 [--fail-fast] [--force] [--slice I/N | --range FIRST-LAST] [--json]
                                          bake many projects, each into OUT_ROOT/<file stem>/
  texstitch info MODEL [--json]           bounds, meshes and textures of a model
  texstitch bake --model M --detail D --center x,y,z --size w,h,d -o OUT_DIR
                 [--rotation qx,qy,qz,qw] [--target CHANNEL] [--no-facing] [--no-occlusion]
                 [--opacity F] [--blend MODE] [--angle-fade START,END] [--depth-fade F]
                 [--padding N|fill] [--name NAME] [--kind KIND] [--strength S]
                 [--normal-convention opengl|directx] [--map KIND=IMAGE]... [--mask IMAGE]
                 [--filter box|sharp|mipmap|point] [--projection box|wrap]
                                          bake one stitch without a project file

bake options:
  -o, --out DIR          folder for the stitched textures (created if missing); each changed
                         texture is written under its original file name
  --gltf OUT.gltf|.glb   also write a copy of the model that references the stitched textures
                         and differs from the source in nothing else
  --json                 print a machine-readable summary on standard output
  --allow-source-dir     allow OUT_DIR to be a folder that holds source files
  --threads N            worker threads (default: all cores; in a batch, cores / jobs each)

batch options (several projects, or --list):
  --list FILE            project paths, one a line (# comments; relative to FILE's folder)
  -j, --jobs N           projects baked at once (default: all cores)
  --memory-budget SIZE   start a project only while the estimates of those running fit
                         (e.g. 8G, 512M; default: half the machine's RAM)
  --fail-fast            start no project after one failed
  --force                also bake projects whose outputs are newer than all their inputs
  --slice I/N            only the I-th (0-based) of N contiguous slices of the list (a farm task)
  --range FIRST-LAST     only the list's projects FIRST to LAST (1-based, a chunk of frames)
  CHANNEL                baseColor (default), normal, metallicRoughness, occlusion, emissive,
                         height
  MODE                   over (default; also: replace), multiply, screen, overlay, add, max, min
  --filter F             how a detail finer than the texture is resampled: box (default; the
                         mean over each texel's footprint), sharp (the least-squares fit for
                         bilinear rendering), mipmap (texstitch 1.0), point (one sample a texel)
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
  4  a batch in which some project failed (the summary names them)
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

// A positive int below 2^31.
bool parse_count(const std::string& v, int* out) {
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n <= 0 || n > 1000000000L) return false;
    *out = static_cast<int>(n);
    return true;
}

// A byte count with an optional K, M, G or T suffix (powers of 1024): "512M", "8G", "1000000".
bool parse_bytes(const std::string& v, std::uint64_t* out) {
    char* end = nullptr;
    const double n = std::strtod(v.c_str(), &end);
    if (v.empty() || end == v.c_str() || !std::isfinite(n) || n <= 0) return false;
    std::string suffix(end);
    if (!suffix.empty() && (suffix.back() == 'B' || suffix.back() == 'b')) suffix.pop_back();
    double scale = 1;
    if (suffix == "K" || suffix == "k") scale = 1024.0;
    else if (suffix == "M" || suffix == "m") scale = 1024.0 * 1024;
    else if (suffix == "G" || suffix == "g") scale = 1024.0 * 1024 * 1024;
    else if (suffix == "T" || suffix == "t") scale = 1024.0 * 1024 * 1024 * 1024;
    else if (!suffix.empty()) return false;
    const double bytes = n * scale;
    if (bytes < 1 || bytes > 1e18) return false;
    *out = static_cast<std::uint64_t>(bytes);
    return true;
}

// Two positive ints joined by `sep`: "3/8", "1-20".
bool parse_pair(const std::string& v, char sep, int* a, int* b, bool first_may_be_zero) {
    const std::size_t at = v.find(sep);
    if (at == std::string::npos) return false;
    const std::string x = v.substr(0, at), y = v.substr(at + 1);
    if (first_may_be_zero && x == "0") {
        *a = 0;
    } else if (!parse_count(x, a)) {
        return false;
    }
    return parse_count(y, b);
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
    {"--fail-fast", [](BakeArgs* a) { a->batch.fail_fast = true; }},
    {"--force", [](BakeArgs* a) { a->batch.force = true; }},
};

// The options that only a batch takes.
const char* const kBatchOnly[] = {"--jobs",  "-j", "--memory-budget", "--fail-fast",
                                  "--force", "--slice",         "--range"};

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
    {"--list", nullptr, "--list needs a file of project paths",
     [](const std::string& v, BakeArgs* a) {
         a->batch.list = v;
         return !v.empty();
     }},
    {"--jobs", "-j", "--jobs needs a positive number",
     [](const std::string& v, BakeArgs* a) { return parse_count(v, &a->batch.jobs); }},
    {"--memory-budget", nullptr, "--memory-budget needs a size, e.g. 8G or 512M",
     [](const std::string& v, BakeArgs* a) { return parse_bytes(v, &a->batch.memory_budget); }},
    {"--slice", nullptr, "--slice must be I/N with 0 <= I < N, e.g. 3/8",
     [](const std::string& v, BakeArgs* a) {
         return parse_pair(v, '/', &a->batch.slice_index, &a->batch.slice_count, true) &&
                a->batch.slice_index < a->batch.slice_count;
     }},
    {"--range", nullptr, "--range must be FIRST-LAST with 1 <= FIRST <= LAST, e.g. 1-20",
     [](const std::string& v, BakeArgs* a) {
         return parse_pair(v, '-', &a->batch.range_first, &a->batch.range_last, false) &&
                a->batch.range_first <= a->batch.range_last;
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
    {"--filter", nullptr, "--filter must be box, sharp, mipmap or point",
     [](const std::string& v, BakeArgs* a) {
         return parse_detail_filter(v, &stitch_options(a).filter);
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
    if (a.is_batch()) {
        if (a.single_form) return "give either project files or --model/--detail, not both";
        if (!a.options.gltf_out.empty())
            return "--gltf names one model copy; it cannot be used with several projects";
        if (a.batch.slice_count > 0 && a.batch.range_first > 0)
            return "give either --slice or --range, not both";
        return "";
    }
    if (!a.batch.first_batch_option.empty())
        return a.batch.first_batch_option + " is for a batch: give several projects or --list";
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
        for (const char* b : kBatchOnly) {
            if (a == b && out->batch.first_batch_option.empty()) out->batch.first_batch_option = a;
        }
        if (const BakeFlag* flag = find_flag(a)) {
            flag->apply(out);
        } else if (const BakeOption* option = find_option(a)) {
            if (i + 1 >= args.size() || !option->apply(args[++i], out)) return option->error;
        } else if (!a.empty() && a[0] == '-') {
            return "unknown option " + a;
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
