// texstitch io: the project file (docs/project-file.md), version 1 of the contract plus the
// optional fields texstitch adds, each with a default that keeps older files meaning the same.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "texstitch/types.h"

namespace texstitch::io {

// One more map of a detail material (docs/detail-maps.md): it lands in the channel its kind
// names, with the stitch's box, mask and fades.
struct ProjectMap {
    MapKind kind = MapKind::Normal;
    std::string image;     // as written in the file: relative to the project file
    float opacity = 1.0f;  // times the stitch's opacity
    BlendMode blend = BlendMode::Over;
    float strength = 1.0f;  // height maps stamped into a normal map: see StitchOptions
    bool directx = false;   // normal maps: green points down
    bool operator==(const ProjectMap& o) const {
        return kind == o.kind && image == o.image && opacity == o.opacity && blend == o.blend &&
               strength == o.strength && directx == o.directx;
    }
};

struct ProjectStitch {
    std::string name;
    std::string detail;  // as written in the file: relative to the project file
    Box box;
    StitchOptions options;         // options.target and options.source describe `detail`
    std::vector<ProjectMap> maps;  // further maps of the same stitch
    std::string mask;     // optional coverage mask for every map, relative to the project file
    bool visible = true;  // hidden stitches are kept but not baked
    // Field by field (floats by value): what a round trip through the file must keep.
    bool operator==(const ProjectStitch& o) const {
        return name == o.name && detail == o.detail && box == o.box && options == o.options &&
               maps == o.maps && mask == o.mask && visible == o.visible;
    }
};

struct Project {
    int version = 1;
    std::string model;  // as written in the file
    std::vector<ProjectStitch> stitches;
    std::string directory;  // directory of the project file; relative paths resolve against it
    // Every field, the directory included.
    bool operator==(const Project& o) const {
        return version == o.version && model == o.model && stitches == o.stitches &&
               directory == o.directory;
    }
};

inline constexpr int kProjectVersion = 1;

// Parses `text`; `name` is used in messages and `directory` stored in the result. Returns "" or
// a one-line error naming the field ("shot.json: stitches[1].size must be 3 numbers").
std::string parse_project(const std::string& text, const std::string& name,
                          const std::string& directory, Project* out,
                          std::vector<std::string>* warnings);
std::string load_project(const std::string& path, Project* out, std::vector<std::string>* warnings);

std::string project_to_json(const Project& project);  // pretty-printed, every field written
std::string save_project(const std::string& path, const Project& project);  // atomic

// Calls `f` on every file path the project holds: the model, each stitch's detail, its mask
// (when it has one) and each of its maps' images, so one rule can rewrite them all.
void for_each_path(Project& project, const std::function<void(std::string&)>& f);

// Absolute path of a path written in the project.
std::string resolve_path(const Project& project, const std::string& relative);
// The path to write for `absolute` in a project stored in `directory` (relative when possible).
std::string relative_path(const std::string& directory, const std::string& absolute);

}  // namespace texstitch::io
