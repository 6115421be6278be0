#include "shared_inputs.h"


namespace texstitch::app {

std::size_t mesh_bytes(const Scene& scene) {
    std::size_t n = 0;
    for (const Primitive& p : scene.primitives) {
        n += p.positions.size() * sizeof(glm::vec3) + p.normals.size() * sizeof(glm::vec3) +
             p.indices.size() * sizeof(std::uint32_t) +
             p.corner_tangents.size() * sizeof(glm::vec4);
        for (const auto& uv : p.uv_sets) n += uv.size() * sizeof(glm::vec2);
    }
    return n;
}

namespace {

// An image's decoded size from its header (half floats decode to floats).
std::size_t decoded_bytes(const io::ImageFileInfo& info) {
    const std::size_t per = info.file_type == "uint8" ? 1 : info.file_type == "uint16" ? 2 : 4;
    return static_cast<std::size_t>(info.width) * static_cast<std::size_t>(info.height) *
           static_cast<std::size_t>(std::max(info.channels, 1)) * per;
}

}  // namespace

void SharedInputs::expect_model(const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++expected_[path];
}

void SharedInputs::release_model(const std::string& path) {
    std::shared_ptr<ModelEntry> dropped;  // freed outside the lock
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = expected_.find(path);
    if (it == expected_.end() || --it->second > 0) return;
    expected_.erase(it);
    auto m = models_.find(path);
    if (m == models_.end()) return;
    dropped = m->second;
    models_.erase(m);
    std::size_t held = dropped->bytes;
    {
        std::lock_guard<std::mutex> t(dropped->textures_mutex);
        for (const auto& [index, tex] : dropped->textures) held += tex->image.pixels.size();
    }
    bytes_ -= std::min(bytes_, held);
}

std::shared_ptr<SharedInputs::ModelEntry> SharedInputs::entry(const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::shared_ptr<ModelEntry>& e = models_[path];
    if (!e) e = std::make_shared<ModelEntry>();
    return e;
}

std::shared_ptr<SharedInputs::ModelEntry> SharedInputs::loaded(const std::string& path) {
    const std::shared_ptr<ModelEntry> e = entry(path);
    std::call_once(e->once, [&] {
        e->error = io::load_model(path, &e->model);
        if (!e->error.empty()) return;
        e->bytes = mesh_bytes(e->model.scene);
        for (const io::ModelImage& mi : e->model.images) {
            e->bytes += mi.embedded.size();
            io::ImageFileInfo info;
            if (!mi.used) continue;
            const std::string err = mi.path.empty()
                                        ? io::read_image_info(mi.embedded, mi.name, &info)
                                        : io::read_image_info(mi.path, &info);
            if (err.empty()) e->texture_estimate += decoded_bytes(info);
        }
        std::lock_guard<std::mutex> lock(mutex_);
        bytes_ += e->bytes;
    });
    return e;
}

std::string SharedInputs::model(const std::string& path, io::Model* out) {
    const std::shared_ptr<ModelEntry> e = loaded(path);
    if (!e->error.empty()) return e->error;
    *out = e->model;
    return {};
}

std::string SharedInputs::texture(const std::string& path, const io::Model& model,
                                  std::size_t index, Image* image, io::ImageFileInfo* info) {
    const std::shared_ptr<ModelEntry> e = entry(path);
    std::shared_ptr<Texture> t;
    {
        std::lock_guard<std::mutex> lock(e->textures_mutex);
        std::shared_ptr<Texture>& slot = e->textures[index];
        if (!slot) slot = std::make_shared<Texture>();
        t = slot;
    }
    std::call_once(t->once, [&] {
        t->error = io::read_model_image(model, index, &t->image, &t->info);
        if (!t->error.empty()) return;
        std::lock_guard<std::mutex> lock(mutex_);
        bytes_ += t->image.pixels.size();
    });
    if (!t->error.empty()) return t->error;
    *image = t->image;
    *info = t->info;
    return {};
}

CollectedLayers SharedInputs::collect(const io::Project& project, const Scene& scene) {
    std::lock_guard<std::mutex> lock(details_mutex_);
    CollectedLayers layers = collect_layers(project, scene, details_);
    // Each pyramid counted once, when first seen (the cache never drops one during a batch).
    for (const StitchLayer& l : layers.layers) {
        if (!seen_pyramids_.insert(l.detail).second) continue;
        std::size_t held = 0;
        for (const DetailPyramid::Level& level : l.detail->levels)
            held += level.texels.size() * sizeof(glm::u16vec4);
        detail_bytes_ += held;
    }
    return layers;
}

std::size_t SharedInputs::estimate(const io::Project& project, const std::string& model_path) {
    const std::shared_ptr<ModelEntry> e = loaded(model_path);
    std::size_t need = 0;
    if (e->error.empty())
        need = mesh_bytes(e->model.scene) + 3 * e->texture_estimate;
    std::vector<std::string> details;
    for (const io::ProjectStitch& s : project.stitches) {
        if (!s.visible) continue;
        details.push_back(io::resolve_path(project, s.detail));
        if (!s.mask.empty()) details.push_back(io::resolve_path(project, s.mask));
        for (const io::ProjectMap& m : s.maps) details.push_back(io::resolve_path(project, m.image));
    }
    for (const std::string& d : details) {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = detail_estimates_.find(d);
        if (it == detail_estimates_.end()) {
            io::ImageFileInfo info;
            std::size_t n = 0;
            if (io::read_image_info(d, &info).empty()) {
                // The decoded image, and its pyramid: 8 bytes a texel, a third more for the mips.
                n = decoded_bytes(info) + static_cast<std::size_t>(info.width) *
                                              static_cast<std::size_t>(info.height) * 8 * 4 / 3;
            }
            it = detail_estimates_.emplace(d, n).first;
        }
        need += it->second;
    }
    return need;
}

std::size_t SharedInputs::bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return bytes_ + detail_bytes_;
}

}  // namespace texstitch::app
