#include "texstitch/io/project.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <set>

#include "texstitch/io/files.h"
#include "texstitch/stitch.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace texstitch::io {

namespace {

constexpr const char* kBlendList = "over (or replace), multiply, screen, overlay, add, max or min";
constexpr const char* kKindList =
    "baseColor, normal, height, roughness, metallic, metallicRoughness, occlusion or emissive";

struct Parser {
    std::string name;
    std::vector<std::string>* warnings;

    std::string fail(const std::string& field, const std::string& what) const {
        return name + ": " + field + " " + what;
    }

    // A warning for each field of `object` that is not in `known`, named `prefix` + the field.
    void warn_unknown(const json& object, const std::string& prefix,
                      const std::set<std::string>& known) const {
        for (auto it = object.begin(); it != object.end(); ++it) {
            if (!known.count(it.key()))
                warnings->push_back(name + ": " + prefix + it.key() +
                                    " is not a field texstitch knows; ignored");
        }
    }

    std::string numbers(const json& v, const std::string& field, std::size_t n, float* out) const {
        if (!v.is_array() || v.size() != n)
            return fail(field, "must be an array of " + std::to_string(n) + " numbers");
        for (std::size_t i = 0; i < n; ++i) {
            if (!v[i].is_number())
                return fail(field, "must be an array of " + std::to_string(n) + " numbers");
            const double d = v[i].get<double>();
            if (!std::isfinite(d) || std::fabs(d) > 3.4e38)
                return fail(field, "holds a value that is not a finite number");
            out[i] = static_cast<float>(d);
        }
        return {};
    }
    std::string number(const json& v, const std::string& field, float* out) const {
        if (!v.is_number()) return fail(field, "must be a number");
        const double d = v.get<double>();
        if (!std::isfinite(d) || std::fabs(d) > 3.4e38)
            return fail(field, "must be a finite number");
        *out = static_cast<float>(d);
        return {};
    }
    std::string boolean(const json& v, const std::string& field, bool* out) const {
        if (!v.is_boolean()) return fail(field, "must be true or false");
        *out = v.get<bool>();
        return {};
    }
    std::string string(const json& v, const std::string& field, std::string* out) const {
        if (!v.is_string()) return fail(field, "must be a string");
        *out = v.get<std::string>();
        return {};
    }

    std::string convention(const json& v, const std::string& field, bool* directx) const {
        std::string c;
        std::string e = string(v, field, &c);
        if (!e.empty()) return e;
        if (c != "opengl" && c != "directx")
            return fail(field, "is '" + c + "'; expected opengl (+Y up) or directx (+Y down)");
        *directx = c == "directx";
        return {};
    }

    std::string map_entry(const json& m, const std::string& at, ProjectMap* out) const {
        if (!m.is_object()) return fail(at, "must be an object");
        static const std::set<std::string> known = {"kind",  "image",    "opacity",
                                                    "blend", "strength", "normalConvention"};
        warn_unknown(m, at + ".", known);
        std::string e, k;
        if (!m.contains("kind")) return fail(at, "has no 'kind'");
        if (!(e = string(m["kind"], at + ".kind", &k)).empty()) return e;
        if (!parse_map_kind(k, &out->kind) || out->kind == MapKind::Auto)
            return fail(at + ".kind", "is '" + k + "'; expected " + kKindList);
        if (!m.contains("image")) return fail(at, "has no 'image'");
        if (!(e = string(m["image"], at + ".image", &out->image)).empty()) return e;
        if (out->image.empty()) return fail(at + ".image", "is empty");
        if (m.contains("opacity") &&
            !(e = number(m["opacity"], at + ".opacity", &out->opacity)).empty())
            return e;
        if (!(out->opacity >= 0.0f && out->opacity <= 1.0f))
            return fail(at + ".opacity", "must lie in [0, 1]");
        if (m.contains("blend")) {
            std::string b;
            if (!(e = string(m["blend"], at + ".blend", &b)).empty()) return e;
            if (!parse_blend_mode(b, &out->blend))
                return fail(at + ".blend", "is '" + b + "'; expected " + kBlendList);
        }
        if (m.contains("strength") &&
            !(e = number(m["strength"], at + ".strength", &out->strength)).empty())
            return e;
        if (!(out->strength >= 0.0f && out->strength <= 1000.0f))
            return fail(at + ".strength", "must lie in [0, 1000]");
        if (m.contains("normalConvention") &&
            !(e = convention(m["normalConvention"], at + ".normalConvention", &out->directx))
                 .empty())
            return e;
        return {};
    }

    std::string stitch(const json& s, const std::string& at, std::size_t index,
                       ProjectStitch* out) const {
        if (!s.is_object()) return fail(at, "must be an object");
        static const std::set<std::string> known = {
            "name",      "detail",           "target",  "center",    "rotation",
            "size",      "opacity",          "facing",  "occlusion", "blend",
            "angleFade", "depthFade",        "padding", "visible",   "kind",
            "strength",  "normalConvention", "maps",    "mask",      "projection"};
        warn_unknown(s, at + ".", known);
        std::string e;
        out->name = "stitch " + std::to_string(index + 1);
        if (s.contains("name") && !(e = string(s["name"], at + ".name", &out->name)).empty())
            return e;
        if (!s.contains("detail")) return fail(at, "has no 'detail' image");
        if (!(e = string(s["detail"], at + ".detail", &out->detail)).empty()) return e;
        if (out->detail.empty()) return fail(at + ".detail", "is empty");
        if (s.contains("target")) {
            std::string t;
            if (!(e = string(s["target"], at + ".target", &t)).empty()) return e;
            if (!parse_channel(t, &out->options.target)) {
                return fail(at + ".target",
                            "is '" + t +
                                "'; expected baseColor, normal, metallicRoughness, occlusion, "
                                "emissive or height");
            }
        }
        float v[4];
        if (!s.contains("center")) return fail(at, "has no 'center'");
        if (!(e = numbers(s["center"], at + ".center", 3, v)).empty()) return e;
        out->box.center = {v[0], v[1], v[2]};
        if (s.contains("rotation")) {
            if (!(e = numbers(s["rotation"], at + ".rotation", 4, v)).empty()) return e;
            out->box.rotation = glm::quat(v[3], v[0], v[1], v[2]);
        }
        if (!s.contains("size")) return fail(at, "has no 'size'");
        if (!(e = numbers(s["size"], at + ".size", 3, v)).empty()) return e;
        out->box.size = {v[0], v[1], v[2]};
        StitchOptions& o = out->options;
        if (s.contains("opacity") &&
            !(e = number(s["opacity"], at + ".opacity", &o.opacity)).empty())
            return e;
        if (s.contains("facing") && !(e = boolean(s["facing"], at + ".facing", &o.facing)).empty())
            return e;
        if (s.contains("occlusion") &&
            !(e = boolean(s["occlusion"], at + ".occlusion", &o.occlusion)).empty())
            return e;
        if (s.contains("visible") &&
            !(e = boolean(s["visible"], at + ".visible", &out->visible)).empty())
            return e;
        if (s.contains("blend")) {
            std::string b;
            if (!(e = string(s["blend"], at + ".blend", &b)).empty()) return e;
            if (!parse_blend_mode(b, &o.blend))
                return fail(at + ".blend", "is '" + b + "'; expected " + kBlendList);
        }
        if (s.contains("projection")) {
            std::string p;
            if (!(e = string(s["projection"], at + ".projection", &p)).empty()) return e;
            if (!parse_projection(p, &o.projection))
                return fail(at + ".projection",
                            "is '" + p + "'; expected box (straight along -Z) or wrap (follows "
                                         "the surface)");
        }
        if (s.contains("kind")) {
            std::string k;
            if (!(e = string(s["kind"], at + ".kind", &k)).empty()) return e;
            if (!parse_map_kind(k, &o.source))
                return fail(at + ".kind", "is '" + k + "'; expected " + kKindList);
        }
        if (s.contains("strength") &&
            !(e = number(s["strength"], at + ".strength", &o.bump_strength)).empty())
            return e;
        if (s.contains("normalConvention") &&
            !(e = convention(s["normalConvention"], at + ".normalConvention", &o.normal_directx))
                 .empty())
            return e;
        if (s.contains("mask")) {
            if (!(e = string(s["mask"], at + ".mask", &out->mask)).empty()) return e;
            if (out->mask.empty()) return fail(at + ".mask", "is empty");
        }
        if (s.contains("maps")) {
            const json& list = s["maps"];
            if (!list.is_array()) return fail(at + ".maps", "must be an array");
            for (std::size_t m = 0; m < list.size(); ++m) {
                ProjectMap map;
                if (!(e = map_entry(list[m], at + ".maps[" + std::to_string(m) + "]", &map))
                         .empty())
                    return e;
                out->maps.push_back(std::move(map));
            }
        }
        if (s.contains("angleFade")) {
            if (!(e = numbers(s["angleFade"], at + ".angleFade", 2, v)).empty()) return e;
            o.angle_fade_start = v[0];
            o.angle_fade_end = v[1];
        }
        if (s.contains("depthFade") &&
            !(e = number(s["depthFade"], at + ".depthFade", &o.depth_fade)).empty())
            return e;
        if (s.contains("padding")) {
            const json& p = s["padding"];
            if (p.is_string() && p.get<std::string>() == "fill") {
                o.padding = kPaddingFill;
            } else if (p.is_number_integer() && p.get<long long>() >= 0 &&
                       p.get<long long>() <= 65535) {
                o.padding = static_cast<int>(p.get<long long>());
            } else {
                return fail(at + ".padding", "must be a texel count from 0 to 65535, or \"fill\"");
            }
        }
        const std::string problem = validate_layer(out->box, o);
        if (!problem.empty()) return name + ": " + at + ": " + problem;
        return {};
    }
};

}  // namespace

std::string parse_project(const std::string& text, const std::string& name,
                          const std::string& directory, Project* out,
                          std::vector<std::string>* warnings) {
    std::vector<std::string> local;
    if (!warnings) warnings = &local;
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        return name + ": not valid JSON (at byte " + std::to_string(e.byte) + ")";
    } catch (const json::exception&) {
        return name + ": not valid JSON (a number out of range)";
    }
    Parser p{name, warnings};
    if (!doc.is_object()) return name + ": a project must be a JSON object";
    if (!doc.contains("version"))
        return name + ": has no 'version' (this texstitch reads version 1)";
    if (!doc["version"].is_number_integer()) return p.fail("version", "must be an integer");
    const long long version = doc["version"].get<long long>();
    if (version != kProjectVersion) {
        return name + ": version " + std::to_string(version) +
               " is not one this texstitch reads (it reads version 1)";
    }
    Project project;
    project.version = static_cast<int>(version);
    project.directory = directory;
    if (!doc.contains("model")) return name + ": has no 'model'";
    std::string e = p.string(doc["model"], "model", &project.model);
    if (!e.empty()) return e;
    if (project.model.empty()) return p.fail("model", "is empty");
    if (doc.contains("stitches")) {
        const json& list = doc["stitches"];
        if (!list.is_array()) return p.fail("stitches", "must be an array");
        for (std::size_t i = 0; i < list.size(); ++i) {
            ProjectStitch s;
            e = p.stitch(list[i], "stitches[" + std::to_string(i) + "]", i, &s);
            if (!e.empty()) return e;
            project.stitches.push_back(std::move(s));
        }
    }
    p.warn_unknown(doc, "", {"version", "model", "stitches"});
    *out = std::move(project);
    return {};
}

std::string load_project(const std::string& path, Project* out,
                         std::vector<std::string>* warnings) {
    std::vector<std::uint8_t> bytes;
    std::string e = read_file(path, &bytes, 64ull << 20);
    if (!e.empty()) return e;
    const std::string dir = fs::absolute(fs::path(path)).parent_path().lexically_normal().string();
    return parse_project(std::string(bytes.begin(), bytes.end()), file_name(path), dir, out,
                         warnings);
}

std::string project_to_json(const Project& project) {
    json doc;
    doc["version"] = project.version;
    doc["model"] = project.model;
    doc["stitches"] = json::array();
    for (const ProjectStitch& s : project.stitches) {
        json j;
        const Box& b = s.box;
        const StitchOptions& o = s.options;
        j["name"] = s.name;
        j["detail"] = s.detail;
        j["target"] = channel_name(o.target);
        j["center"] = {b.center.x, b.center.y, b.center.z};
        j["rotation"] = {b.rotation.x, b.rotation.y, b.rotation.z, b.rotation.w};
        j["size"] = {b.size.x, b.size.y, b.size.z};
        j["projection"] = projection_name(o.projection);
        j["opacity"] = o.opacity;
        j["facing"] = o.facing;
        j["occlusion"] = o.occlusion;
        j["blend"] = blend_mode_name(o.blend);
        j["angleFade"] = {o.angle_fade_start, o.angle_fade_end};
        j["depthFade"] = o.depth_fade;
        if (o.padding == kPaddingFill)
            j["padding"] = "fill";
        else
            j["padding"] = o.padding;
        j["kind"] = map_kind_name(o.source);
        j["strength"] = o.bump_strength;
        j["normalConvention"] = o.normal_directx ? "directx" : "opengl";
        if (!s.mask.empty()) j["mask"] = s.mask;
        j["maps"] = json::array();
        for (const ProjectMap& m : s.maps) {
            j["maps"].push_back({{"kind", map_kind_name(m.kind)},
                                 {"image", m.image},
                                 {"opacity", m.opacity},
                                 {"blend", blend_mode_name(m.blend)},
                                 {"strength", m.strength},
                                 {"normalConvention", m.directx ? "directx" : "opengl"}});
        }
        j["visible"] = s.visible;
        doc["stitches"].push_back(j);
    }
    return doc.dump(2) + "\n";
}

std::string save_project(const std::string& path, const Project& project) {
    const std::string text = project_to_json(project);
    return write_file_atomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

void for_each_path(Project& project, const std::function<void(std::string&)>& f) {
    f(project.model);
    for (ProjectStitch& s : project.stitches) {
        f(s.detail);
        if (!s.mask.empty()) f(s.mask);
        for (ProjectMap& m : s.maps) f(m.image);
    }
}

std::string resolve_path(const Project& project, const std::string& relative) {
    const fs::path p(relative);
    if (p.is_absolute()) return p.lexically_normal().string();
    return (fs::path(project.directory) / p).lexically_normal().string();
}

std::string relative_path(const std::string& directory, const std::string& absolute) {
    const fs::path rel = fs::path(absolute).lexically_relative(directory);
    return rel.empty() ? absolute : rel.string();
}

}  // namespace texstitch::io
