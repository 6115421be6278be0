// texstitch: the executable. `texstitch bake ...` and `texstitch info ...` run headless,
// `texstitch --screenshot OUT.png [MODEL|PROJECT]` renders the editor offscreen, anything else
// opens the editor window.
#include <cstdio>
#include <string>
#include <vector>

#include "bake.h"
#include "cli.h"
#include "cli_print.h"
#include "host.h"

namespace {

bool parse_size(const std::string& s, int* w, int* h) {
    return std::sscanf(s.c_str(), "%dx%d", w, h) == 2 && *w >= 64 && *h >= 64 && *w <= 8192 &&
           *h <= 8192;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace texstitch::app;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "bake")
        return run_bake_command(std::vector<std::string>(args.begin() + 1, args.end()));
    if (!args.empty() && args[0] == "info")
        return run_info_command(std::vector<std::string>(args.begin() + 1, args.end()));
    if (!args.empty() && (args[0] == "-h" || args[0] == "--help")) {
        std::fputs(usage_text().c_str(), stdout);
        return 0;
    }
    if (!args.empty() && args[0] == "--version") {
        std::puts("texstitch 0.1.0");
        return 0;
    }
    ScreenshotOptions shot;
    bool screenshot = false;
    std::string input;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](const char* what) -> const std::string* {
            if (i + 1 >= args.size()) {
                std::fprintf(stderr, "texstitch: %s needs %s\n", a.c_str(), what);
                return nullptr;
            }
            return &args[++i];
        };
        if (a == "--screenshot") {
            const std::string* v = value("an output PNG path");
            if (!v) return kExitUsage;
            shot.out = *v;
            screenshot = true;
        } else if (a == "--size") {
            const std::string* v = value("WIDTHxHEIGHT");
            if (!v || !parse_size(*v, &shot.width, &shot.height)) {
                std::fprintf(stderr, "texstitch: --size needs WIDTHxHEIGHT, 64 to 8192 each\n");
                return kExitUsage;
            }
        } else if (a == "--view") {
            const std::string* v = value("YAW,PITCH in degrees");
            if (!v ||
                std::sscanf(v->c_str(), "%f,%f", &shot.yaw_degrees, &shot.pitch_degrees) != 2) {
                std::fprintf(stderr, "texstitch: --view needs YAW,PITCH in degrees\n");
                return kExitUsage;
            }
            shot.has_view = true;
        } else if (a == "--boxes") {
            const std::string* v = value("all, selected or none");
            const std::string b = v ? *v : "";
            if (b != "all" && b != "selected" && b != "none") {
                std::fprintf(stderr, "texstitch: --boxes needs all, selected or none\n");
                return kExitUsage;
            }
            shot.boxes = b == "all"        ? texstitch::editor::BoxesShown::All
                         : b == "selected" ? texstitch::editor::BoxesShown::Selected
                                           : texstitch::editor::BoxesShown::None;
        } else if (a == "--zoom") {
            const std::string* v = value("a factor");
            if (!v || std::sscanf(v->c_str(), "%f", &shot.zoom) != 1 || !(shot.zoom >= 0.01f) ||
                !(shot.zoom <= 1000.0f)) {
                std::fprintf(stderr, "texstitch: --zoom needs a factor from 0.01 to 1000\n");
                return kExitUsage;
            }
        } else if (a == "--select") {
            const std::string* v = value("a stitch number (0-based)");
            if (!v || std::sscanf(v->c_str(), "%d", &shot.select) != 1 || shot.select < 0) {
                std::fprintf(stderr, "texstitch: --select needs a stitch number (0-based)\n");
                return kExitUsage;
            }
        } else if (!a.empty() && a[0] == '-') {
            print_line(stderr, "texstitch: unknown option " + a + " (see texstitch --help)");
            return kExitUsage;
        } else if (input.empty()) {
            input = a;
        } else {
            std::fprintf(stderr, "texstitch: open one model or project at a time\n");
            return kExitUsage;
        }
    }
    if (screenshot) {
        shot.input = input;
        return run_screenshot(shot);
    }
    return run_editor_window(input);
}
