// texstitch app: the command line's arguments as plain structs, and the parsers that fill them.
// Parsing reads no file: a parser only checks that the arguments make a command, so every error
// it returns is a usage error (exit code kExitUsage). Loading and baking come after (cli.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bake.h"
#include "texstitch/io/project.h"

namespace texstitch::app {

// The single-stitch form, `bake --model M --detail D --center x,y,z --size w,h,d ...`: one stitch
// without a project file. Paths are as given (relative to the working folder).
struct SingleStitchArgs {
    std::string model;
    std::string detail;
    std::string name = "stitch";
    // The stitch: box, options (target, kind, blend, fades, padding, ...), further maps (kind and
    // image only; strength and convention come from options) and mask. Its name and detail are
    // the fields above.
    io::ProjectStitch stitch;
    bool has_center = false;
    bool has_size = false;
};

// The batch options of `texstitch bake A.json B.json ... -o OUT_ROOT` (docs/command-line.md).
struct BatchArgs {
    std::string list;                 // --list FILE: one project path a line
    int jobs = 0;                     // --jobs N: projects baked at once (0: the machine's cores)
    std::uint64_t memory_budget = 0;  // --memory-budget SIZE in bytes (0: half the machine's RAM)
    bool fail_fast = false;           // --fail-fast: start no project after one failed
    bool force = false;               // --force: bake projects whose outputs are up to date too
    int slice_index = -1;             // --slice I/N: the I-th of N contiguous slices (0-based)
    int slice_count = 0;
    int range_first = 0;  // --range A-B: the list's projects A to B (1-based, inclusive)
    int range_last = 0;
    std::string first_batch_option;  // the first batch-only option given, for messages
};

// `texstitch bake ...`.
struct BakeArgs {
    bool help = false;                  // -h / --help: print usage_text() and nothing else
    std::vector<std::string> projects;  // PROJECT.json files, as given
    bool single_form = false;           // --model, --detail or --map: bake `single`, no project
    SingleStitchArgs single;
    std::string out_dir;  // -o: each project's textures go here
    bool json = false;    // --json: a machine-readable summary on standard output
    // --gltf, --allow-source-dir, --threads. out_dir is left empty: the bake takes the folder
    // from `out_dir` above.
    BakeOptions options;
    BatchArgs batch;
    // A batch: more than one project, or --list. Each project's textures then go to
    // out_dir/<project file stem>/.
    bool is_batch() const { return projects.size() > 1 || !batch.list.empty(); }
};

// Parses the arguments after "bake" into *out, which must be a default BakeArgs. Returns "" or a
// one-line usage error without the "texstitch bake: " prefix. Stops at the first error, or at -h /
// --help (out->help).
std::string parse_bake_args(const std::vector<std::string>& args, BakeArgs* out);

// `texstitch info MODEL [--json]`.
struct InfoArgs {
    bool help = false;  // -h / --help
    bool json = false;
    std::string model;  // the last path given
};

// Parses the arguments after "info" into *out, which must be a default InfoArgs. Returns "" or a
// one-line usage error without the "texstitch info: " prefix. Stops at the first error, or at -h /
// --help (out->help).
std::string parse_info_args(const std::vector<std::string>& args, InfoArgs* out);

// The text of `texstitch --help`.
std::string usage_text();

}  // namespace texstitch::app
