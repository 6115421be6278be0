// texstitch app: the command line (`texstitch bake ...`).
#pragma once

#include <string>
#include <vector>

namespace texstitch::app {

// Runs `texstitch bake` with the arguments after "bake". Returns the process exit code.
int run_bake_command(const std::vector<std::string>& args);

// `texstitch info MODEL`: bounds, primitives, materials and textures of a model.
int run_info_command(const std::vector<std::string>& args);

std::string usage_text();

}  // namespace texstitch::app
