// texstitch io: the project file (docs/project-file.md), version 1 of the contract plus the
// optional fields texstitch adds, each with a default that keeps older files meaning the same.
#pragma once

#include <string>
#include <vector>

#include "texstitch/types.h"

namespace texstitch::io {

struct ProjectStitch {
    std::string name;
    std::string detail;  // as written in the file: relative to the project file
    Box box;
    StitchOptions options;
    bool visible = true;  // hidden stitches are kept but not baked
};

struct Project {
    int version = 1;
    std::string model;  // as written in the file
    std::vector<ProjectStitch> stitches;
    std::string directory;  // directory of the project file; relative paths resolve against it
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

// Absolute path of a path written in the project.
std::string resolve_path(const Project& project, const std::string& relative);
// The path to write for `absolute` in a project stored in `directory` (relative when possible).
std::string relative_path(const std::string& directory, const std::string& absolute);

}  // namespace texstitch::io
