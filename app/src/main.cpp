// texstitch: the executable. `texstitch bake ...` runs headless; anything else opens the editor.
#include <cstdio>
#include <string>
#include <vector>

#include "cli.h"

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "bake") {
        return texstitch::app::run_bake_command(
            std::vector<std::string>(args.begin() + 1, args.end()));
    }
    if (!args.empty() && args[0] == "info") {
        return texstitch::app::run_info_command(
            std::vector<std::string>(args.begin() + 1, args.end()));
    }
    if (!args.empty() && (args[0] == "-h" || args[0] == "--help")) {
        std::fputs(texstitch::app::usage_text().c_str(), stdout);
        return 0;
    }
    if (!args.empty() && args[0] == "--version") {
        std::puts("texstitch 0.1.0");
        return 0;
    }
    std::fprintf(stderr,
                 "texstitch: the editor is not part of this build yet; use `texstitch bake` (see "
                 "texstitch --help)\n");
    return 2;
}
