// texstitch app: the decoded inputs the bakes of one batch share (`texstitch bake A.json B.json
// ...`, cli_batch.cpp). Each model is parsed once, each of its textures decoded once and each
// detail decoded and prepared once, however many projects use them; every bake gets its own
// copy of what it changes (the model's record and the textures it stamps). Thread-safe: the
// batch's jobs call it concurrently.
//
// A model and its textures are dropped when the last project that announced it (expect_model)
// has finished with it (release_model), so a long batch over many assets holds only what the
// projects still to come need. Details stay for the whole batch.
#pragma once

#include <atomic>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "layers.h"
#include "texstitch/io/image_io.h"
#include "texstitch/io/model.h"

namespace texstitch::app {

class SharedInputs {
  public:
    // One more project will bake the model at `path` (absolute).
    void expect_model(const std::string& path);
    // That project is done with it: the last one to be done drops the model and its textures.
    void release_model(const std::string& path);

    // The model at `path` (absolute), parsed on first use, copied into *out. "" or the loader's
    // one-line error (a failed load is remembered, not retried).
    std::string model(const std::string& path, io::Model* out);
    // Texture `index` of the model at `path` (as model() gave it), decoded on first use, copied
    // into *image and *info. "" or read_model_image's error.
    std::string texture(const std::string& path, const io::Model& model, std::size_t index,
                        Image* image, io::ImageFileInfo* info);
    // collect_layers over the shared detail cache.
    CollectedLayers collect(const io::Project& project, const Scene& scene);

    // What baking `project` on the model at `model_path` (absolute) needs, in bytes, before it
    // starts: the mesh, each texture the model uses three times over (the shared decoded copy,
    // the bake's own copy and its per-texel state), each detail image with its pyramid. Parses
    // the model if nobody has (the bake then finds it parsed); reads only image headers. A model
    // that does not load counts as nothing (its bake fails at once).
    std::size_t estimate(const io::Project& project, const std::string& model_path);

    // Bytes of decoded data held now (models' meshes, textures, details and their pyramids).
    std::size_t bytes() const;

  private:
    struct Texture {
        std::once_flag once;
        Image image;
        io::ImageFileInfo info;
        std::string error;
    };
    struct ModelEntry {
        std::once_flag once;
        io::Model model;
        std::string error;
        std::size_t bytes = 0;
        std::size_t texture_estimate = 0;  // the used textures' decoded bytes, from headers
        std::mutex textures_mutex;
        std::map<std::size_t, std::shared_ptr<Texture>> textures;
    };
    std::shared_ptr<ModelEntry> entry(const std::string& path);
    std::shared_ptr<ModelEntry> loaded(const std::string& path);  // entry(), parsed once

    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<ModelEntry>> models_;
    std::map<std::string, int> expected_;
    std::size_t bytes_ = 0;  // models and textures
    std::map<std::string, std::size_t> detail_estimates_;  // by path, under mutex_
    std::mutex details_mutex_;
    DetailCache details_;
    std::set<const DetailPyramid*> seen_pyramids_;
    std::atomic<std::size_t> detail_bytes_{0};
};

// Bytes of a model's decoded mesh (positions, normals, UVs, indices, ...), for memory estimates.
std::size_t mesh_bytes(const Scene& scene);

}  // namespace texstitch::app
