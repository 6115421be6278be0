// texstitch app: the bake pipeline shared by `texstitch bake` and the editor's Export. Loads a
// project's model, textures and details, stitches every visible layer in order, and writes each
// changed texture into the output folder under its original file name.
#pragma once

#include <string>
#include <vector>

#include "texstitch/io/image_io.h"
#include "texstitch/io/model.h"
#include "texstitch/io/project.h"
#include "texstitch/stitch.h"

namespace texstitch::app {

enum ExitCode : int {
    kExitOk = 0,
    kExitWriteFailed = 1,  // the inputs were fine but an output could not be written
    kExitUsage = 2,        // bad command line
    kExitBadInput = 3,     // a model, image or project file is missing, malformed or invalid
};

struct BakeOptions {
    std::string out_dir;
    bool allow_source_dir = false;  // allow writing into a folder that holds source files
    int threads = 0;                // 0: the machine's cores
    // Also write a copy of the model (.gltf or .glb) that references the stitched textures and
    // differs from the source in nothing else (io/gltf_writer.h). glTF and GLB models only.
    std::string gltf_out;
};

struct BakeOutput {
    int image = -1;
    std::string path;  // file written
};

struct BakeResult {
    io::Model model;
    StackReport report;
    // Per report.stitches entry (one per map of each stitch): its stitch's name, and its options
    // (target channel, map kind, ...).
    std::vector<std::string> stitch_names;
    std::vector<StitchOptions> layer_options;
    std::vector<BakeOutput> outputs;
    std::string gltf_written;           // the model copy, when one was asked for
    std::vector<std::string> warnings;  // loader and project warnings
};

class SharedInputs;  // shared_inputs.h

// Returns "" or a one-line error; *code says which kind of failure it was. With `shared` (a
// batch), the model, its textures and the details come from there, decoded once for every
// project of the batch; the result is byte for byte the same.
std::string bake(const io::Project& project, const BakeOptions& options, BakeResult* result,
                 ExitCode* code, SharedInputs* shared = nullptr);

}  // namespace texstitch::app
