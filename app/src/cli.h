// texstitch app: the command line, `texstitch bake ...` and `texstitch info ...`. Each command is
// parse (cli_args.h), then the work, then print (cli_print.h).
#pragma once

#include <string>
#include <vector>

#include "cli_args.h"

namespace texstitch::app {

// Runs `texstitch bake` with the arguments after "bake". Returns the process exit code.
int run_bake_command(const std::vector<std::string>& args);

// `texstitch info MODEL`: bounds, primitives, materials and textures of a model.
int run_info_command(const std::vector<std::string>& args);

}  // namespace texstitch::app
