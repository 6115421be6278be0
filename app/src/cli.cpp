#include "cli.h"

#include <cstdio>
#include <filesystem>

#include "bake.h"
#include "cli_batch.h"
#include "cli_print.h"

namespace fs = std::filesystem;

namespace texstitch::app {

namespace {

int bake_usage_error(const std::string& message) {
    print_line(stderr, "texstitch bake: " + message + " (see texstitch bake --help)");
    return kExitUsage;
}

std::string absolute(const std::string& path) {
    return fs::absolute(path).lexically_normal().string();
}

// The single-stitch form as a project of one stitch in the working folder, every path made
// absolute, --strength and --normal-convention applied to every map.
io::Project single_stitch_project(const SingleStitchArgs& single) {
    io::Project project;
    project.directory = fs::current_path().string();
    project.model = absolute(single.model);
    io::ProjectStitch s = single.stitch;
    s.detail = absolute(single.detail);
    s.name = single.name;
    if (!s.mask.empty()) s.mask = absolute(s.mask);
    for (io::ProjectMap& m : s.maps) {
        m.image = absolute(m.image);
        m.strength = s.options.bump_strength;
        m.directx = s.options.normal_directx;
    }
    project.stitches.push_back(s);
    return project;
}

}  // namespace

int run_bake_command(const std::vector<std::string>& args) {
    BakeArgs a;
    const std::string usage = parse_bake_args(args, &a);
    if (!usage.empty()) return bake_usage_error(usage);
    if (a.help) {
        std::fputs(usage_text().c_str(), stdout);
        return kExitOk;
    }
    if (a.is_batch()) return run_batch(a);

    io::Project project;
    BakeResult result;
    if (a.single_form) {
        project = single_stitch_project(a.single);
    } else {
        const std::string err = io::load_project(a.projects[0], &project, &result.warnings);
        if (!err.empty()) {
            print_line(stderr, "texstitch bake: " + err);
            return kExitBadInput;
        }
    }

    BakeOptions options = a.options;
    options.out_dir = a.out_dir;
    ExitCode code = kExitOk;
    const std::string err = bake(project, options, &result, &code);
    if (!err.empty()) {
        print_bake_error(err, code, a.json);
        return code;
    }
    print_bake_result(result, a.json);
    return kExitOk;
}

int run_info_command(const std::vector<std::string>& args) {
    InfoArgs a;
    const std::string usage = parse_info_args(args, &a);
    if (!usage.empty()) {
        print_line(stderr, "texstitch info: " + usage);
        return kExitUsage;
    }
    if (a.help) {
        std::fputs(usage_text().c_str(), stdout);
        return kExitOk;
    }
    io::Model model;
    const std::string err = io::load_model(a.model, &model);
    if (!err.empty()) {
        print_line(stderr, "texstitch info: " + err);
        return kExitBadInput;
    }
    print_model_info(a.model, model, a.json);
    return kExitOk;
}

}  // namespace texstitch::app
