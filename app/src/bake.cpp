#include "bake.h"

#include <filesystem>
#include <map>

#include "layers.h"
#include "shared_inputs.h"
#include "texstitch/io/files.h"
#include "texstitch/io/gltf_writer.h"

namespace fs = std::filesystem;

namespace texstitch::app {

namespace {

std::string canonical_dir(const std::string& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(fs::absolute(p), ec);
    return ec ? fs::absolute(p).lexically_normal().string() : c.string();
}

}  // namespace

std::string bake(const io::Project& project, const BakeOptions& options, BakeResult* result,
                 ExitCode* code, SharedInputs* shared) {
    *code = kExitBadInput;
    const std::string model_path = io::resolve_path(project, project.model);
    std::string err = shared ? shared->model(model_path, &result->model)
                             : io::load_model(model_path, &result->model);
    if (!err.empty()) return err;
    io::Model& model = result->model;
    result->warnings.insert(result->warnings.end(), model.warnings.begin(), model.warnings.end());

    // Every visible stitch as its layers: its own detail and each further map, each decoded
    // once and prepared for the channel it lands in.
    DetailCache cache;
    CollectedLayers collected =
        shared ? shared->collect(project, model.scene) : collect_layers(project, model.scene, cache);
    if (!collected.errors.empty()) {
        const auto& [index, why] = *collected.errors.begin();
        const io::ProjectStitch& s = project.stitches[static_cast<std::size_t>(index)];
        return "stitches[" + std::to_string(index) + "] ('" + s.name + "'): " + why;
    }
    const std::vector<StitchLayer>& layers = collected.layers;
    for (std::size_t i = 0; i < layers.size(); ++i) {
        result->stitch_names.push_back(
            project.stitches[static_cast<std::size_t>(collected.owners[i])].name);
        result->layer_options.push_back(layers[i].options);
    }

    if (!options.gltf_out.empty()) {
        const std::string ext = io::lower_extension(model_path);
        if (ext != ".gltf" && ext != ".glb") {
            *code = kExitUsage;
            return options.gltf_out + ": a model copy can only be written for a glTF or GLB model";
        }
        const std::string out_ext = io::lower_extension(options.gltf_out);
        if (out_ext != ".gltf" && out_ext != ".glb") {
            *code = kExitUsage;
            return options.gltf_out + ": the model copy must be named .gltf or .glb";
        }
        const std::string gltf_dir =
            canonical_dir(fs::absolute(options.gltf_out).parent_path().string());
        if (!options.allow_source_dir &&
            gltf_dir == canonical_dir(fs::path(model_path).parent_path().string())) {
            *code = kExitUsage;
            return options.gltf_out +
                   ": is in the source model's folder; choose another folder (or pass "
                   "--allow-source-dir)";
        }
    }

    Stitcher stitcher(model.scene);
    if (options.threads > 0) stitcher.set_threads(options.threads);

    // Decode only the textures some layer stamps.
    std::vector<Image> images(model.images.size());
    std::vector<io::ImageFileInfo> infos(model.images.size());
    std::vector<bool> loaded(model.images.size(), false);
    for (const StitchLayer& layer : layers) {
        for (const auto& [image, rect] : stitcher.plan(layer)) {
            if (loaded[static_cast<std::size_t>(image)]) continue;
            const std::size_t i = static_cast<std::size_t>(image);
            err = shared ? shared->texture(model_path, model, i, &images[i], &infos[i])
                         : io::read_model_image(model, i, &images[i], &infos[i]);
            if (!err.empty()) return err;
            loaded[i] = true;
        }
    }

    result->report = stitcher.apply(images, layers);
    for (std::size_t i = 0; i < result->report.stitches.size(); ++i) {
        const StitchReport& r = result->report.stitches[i];
        if (!r.error.empty()) return "stitch '" + result->stitch_names[i] + "': " + r.error;
    }

    // Where to write, and never over a source unless told to.
    *code = kExitWriteFailed;
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    if (!fs::is_directory(options.out_dir, ec))
        return options.out_dir + ": cannot create the output folder";
    const std::string out_dir = canonical_dir(options.out_dir);
    if (!options.allow_source_dir) {
        std::vector<std::string> source_dirs = {
            canonical_dir(fs::path(model_path).parent_path().string())};
        for (const io::ModelImage& mi : model.images) {
            if (!mi.path.empty())
                source_dirs.push_back(canonical_dir(fs::path(mi.path).parent_path().string()));
        }
        for (const std::string& d : source_dirs) {
            if (d == out_dir) {
                *code = kExitUsage;
                return options.out_dir +
                       ": is the folder of the source files; choose another output folder (or pass "
                       "--allow-source-dir to write there)";
            }
        }
    }
    for (int image : result->report.changed_images) {
        const io::ModelImage& mi = model.images[static_cast<std::size_t>(image)];
        const std::string path = (fs::path(out_dir) / mi.name).string();
        if (!options.allow_source_dir && !mi.path.empty() && io::same_file(path, mi.path)) {
            *code = kExitUsage;
            return path + ": would overwrite a source texture";
        }
        err = io::write_image_atomic(path, images[static_cast<std::size_t>(image)],
                                     infos[static_cast<std::size_t>(image)]);
        if (!err.empty()) return err;
        result->outputs.push_back({image, path});
    }
    if (!options.gltf_out.empty()) {
        std::map<int, std::string> stitched;
        for (const BakeOutput& o : result->outputs) stitched[o.image] = o.path;
        err = io::write_gltf_copy(model_path, options.gltf_out, stitched);
        if (!err.empty()) return err;
        result->gltf_written = options.gltf_out;
    }
    *code = kExitOk;
    return {};
}

}  // namespace texstitch::app
