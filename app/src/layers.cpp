#include "layers.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "texstitch/io/image_io.h"

namespace texstitch::app {

const DetailCache::Source& DetailCache::image(const std::string& path) {
    auto it = images_.find(path);
    if (it == images_.end()) {
        auto s = std::make_unique<Source>();
        s->path = path;
        io::ImageFileInfo info;
        s->error = io::read_image(path, &s->image, &info);
        it = images_.emplace(path, std::move(s)).first;
    }
    return *it->second;
}

const DetailPyramid* DetailCache::pyramid(const std::string& path, const DetailPrepare& how,
                                          const std::string& mask_path, std::string* error) {
    const std::string key = path + '\n' + std::to_string(static_cast<int>(how.values)) + '\n' +
                            std::to_string(how.from_height) + '\n' +
                            std::to_string(how.bump_strength) + '\n' + std::to_string(how.directx) +
                            '\n' + mask_path;
    auto it = pyramids_.find(key);
    if (it == pyramids_.end()) {
        Entry e;
        const Source& src = image(path);
        const Source* mask = mask_path.empty() ? nullptr : &image(mask_path);
        if (!src.error.empty()) {
            e.error = src.error;
        } else if (mask && !mask->error.empty()) {
            e.error = "mask " + mask->error;
        } else {
            DetailPrepare h = how;
            h.mask = mask ? &mask->image : nullptr;
            e.pyramid = std::make_unique<DetailPyramid>();
            e.error = prepare_detail(src.image, h, e.pyramid.get());
            if (!e.error.empty()) {
                e.error = path + ": " + e.error;
                e.pyramid.reset();
            }
        }
        it = pyramids_.emplace(key, std::move(e)).first;
    }
    it->second.used = true;
    if (!it->second.pyramid) *error = it->second.error;
    return it->second.pyramid.get();
}

bool DetailCache::trim(std::size_t keep) {
    bool dropped = false;
    if (pyramids_.size() > keep) {
        for (auto it = pyramids_.begin(); it != pyramids_.end();) {
            if (!it->second.used) {
                it = pyramids_.erase(it);
                dropped = true;
            } else {
                ++it;
            }
        }
    }
    for (auto& [key, e] : pyramids_) e.used = false;
    return dropped;
}

void DetailCache::clear() {
    pyramids_.clear();
    images_.clear();
}

MapKind guess_map_kind(const std::string& path, const Image& image) {
    std::string name = path.substr(path.find_last_of("/\\") + 1);
    name = name.substr(0, name.find_last_of('.'));
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    // Split into words at anything that is not a letter.
    std::vector<std::string> words;
    std::string word;
    for (char c : name + " ") {
        if (std::isalpha(static_cast<unsigned char>(c))) {
            word += c;
        } else if (!word.empty()) {
            words.push_back(word);
            word.clear();
        }
    }
    const struct {
        const char* word;
        MapKind kind;
    } table[] = {{"normal", MapKind::Normal},
                 {"normals", MapKind::Normal},
                 {"nrm", MapKind::Normal},
                 {"nor", MapKind::Normal},
                 {"n", MapKind::Normal},
                 {"height", MapKind::Height},
                 {"bump", MapKind::Height},
                 {"disp", MapKind::Height},
                 {"displacement", MapKind::Height},
                 {"h", MapKind::Height},
                 {"roughness", MapKind::Roughness},
                 {"rough", MapKind::Roughness},
                 {"r", MapKind::Roughness},
                 {"metallic", MapKind::Metallic},
                 {"metalness", MapKind::Metallic},
                 {"metal", MapKind::Metallic},
                 {"m", MapKind::Metallic},
                 {"metallicroughness", MapKind::MetallicRoughness},
                 {"ao", MapKind::Occlusion},
                 {"occlusion", MapKind::Occlusion},
                 {"emissive", MapKind::Emissive},
                 {"emission", MapKind::Emissive},
                 {"albedo", MapKind::Color},
                 {"color", MapKind::Color},
                 {"colour", MapKind::Color},
                 {"diffuse", MapKind::Color},
                 {"basecolor", MapKind::Color}};
    // The last word that names a kind wins ("scar_rough_n" is rarely written; "rock_normal" is).
    for (auto w = words.rbegin(); w != words.rend(); ++w)
        for (const auto& t : table)
            if (*w == t.word) return t.kind;
    if (validate_image(image).empty()) {
        // From the pixels: grey, or bluish with red and green around the middle.
        double r = 0, g = 0, b = 0, spread = 0;
        const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
        const std::size_t step = std::max<std::size_t>(1, n / 4096);
        std::size_t count = 0;
        for (std::size_t i = 0; i < n; i += step, ++count) {
            float v[4] = {0, 0, 0, 1};
            const int ch = image.channels;
            const std::size_t bpc = static_cast<std::size_t>(bytes_per_channel(image.type));
            for (int c = 0; c < ch && c < 3; ++c) {
                const std::uint8_t* p =
                    image.pixels.data() +
                    (i * static_cast<std::size_t>(ch) + static_cast<std::size_t>(c)) * bpc;
                if (image.type == PixelType::U8) {
                    v[c] = *p / 255.0f;
                } else if (image.type == PixelType::U16) {
                    std::uint16_t x;
                    std::memcpy(&x, p, 2);
                    v[c] = x / 65535.0f;
                } else {
                    std::memcpy(&v[c], p, 4);
                }
            }
            if (ch < 3) v[1] = v[2] = v[0];
            r += static_cast<double>(v[0]);
            g += static_cast<double>(v[1]);
            b += static_cast<double>(v[2]);
            spread += static_cast<double>(std::fabs(v[0] - v[1]) + std::fabs(v[1] - v[2]));
        }
        if (count > 0) {
            r /= count;
            g /= count;
            b /= count;
            spread /= count;
            if (image.channels <= 2 || spread < 0.01) return MapKind::Height;
            if (b > 0.7 && std::fabs(r - 0.5) < 0.15 && std::fabs(g - 0.5) < 0.15)
                return MapKind::Normal;
        }
    }
    return MapKind::Color;
}

std::array<bool, kChannelCount> scene_channels(const Scene& scene) {
    std::array<bool, kChannelCount> has{};
    for (const Material& m : scene.materials)
        for (int c = 0; c < kChannelCount; ++c)
            has[static_cast<std::size_t>(c)] = has[static_cast<std::size_t>(c)] ||
                                               m.channels[static_cast<std::size_t>(c)].image >= 0;
    return has;
}

std::vector<MapLayer> map_layers(const io::Project& project, const io::ProjectStitch& stitch,
                                 const std::array<bool, kChannelCount>& channels) {
    std::vector<MapLayer> out;
    MapLayer own;
    own.image = io::resolve_path(project, stitch.detail);
    own.options = stitch.options;
    out.push_back(own);
    bool brings_normals =
        resolve_map_kind(stitch.options.source, stitch.options.target) == MapKind::Normal;
    for (const io::ProjectMap& m : stitch.maps) brings_normals |= m.kind == MapKind::Normal;
    const auto has = [&](Channel c) { return channels[static_cast<std::size_t>(c)]; };
    for (std::size_t i = 0; i < stitch.maps.size(); ++i) {
        const io::ProjectMap& m = stitch.maps[i];
        MapLayer l;
        l.map = static_cast<int>(i);
        l.image = io::resolve_path(project, m.image);
        l.options = stitch.options;
        l.options.source = m.kind;
        l.options.opacity = stitch.options.opacity * m.opacity;
        l.options.blend = m.blend;
        l.options.bump_strength = m.strength;
        l.options.normal_directx = m.directx;
        std::vector<Channel> targets;
        if (m.kind == MapKind::Height) {
            if (has(Channel::Height)) targets.push_back(Channel::Height);
            if (has(Channel::Normal) && !brings_normals) targets.push_back(Channel::Normal);
            if (targets.empty()) targets.push_back(Channel::Height);
        } else {
            targets.push_back(default_channel(m.kind));
        }
        for (Channel c : targets) {
            l.options.target = c;
            out.push_back(l);
        }
    }
    return out;
}

namespace {
bool has_alpha(const Image& img) {
    return img.channels == 2 || img.channels == 4;
}
}  // namespace

CollectedLayers collect_layers(const io::Project& project, const Scene& scene, DetailCache& cache) {
    CollectedLayers out;
    const std::array<bool, kChannelCount> channels = scene_channels(scene);
    for (std::size_t i = 0; i < project.stitches.size(); ++i) {
        const io::ProjectStitch& s = project.stitches[i];
        if (!s.visible) continue;
        const int owner = static_cast<int>(i);
        std::string error;
        std::vector<StitchLayer> layers;
        const std::string own = io::resolve_path(project, s.detail);
        const std::string mask = s.mask.empty() ? "" : io::resolve_path(project, s.mask);
        for (const MapLayer& m : map_layers(project, s, channels)) {
            error = validate_layer(s.box, m.options);
            if (!error.empty()) break;
            // Without a mask of its own, a map with no alpha takes the shape of the stitch's own
            // detail when that has one: the scar's colour cut-out shapes its normals too.
            std::string mask_path = mask;
            if (mask_path.empty() && m.map >= 0) {
                const DetailCache::Source& src = cache.image(m.image);
                const DetailCache::Source& primary = cache.image(own);
                if (src.error.empty() && primary.error.empty() && !has_alpha(src.image) &&
                    has_alpha(primary.image))
                    mask_path = own;
            }
            const DetailPyramid* p =
                cache.pyramid(m.image, detail_prepare_for(m.options), mask_path, &error);
            if (!p) break;
            StitchLayer layer;
            layer.detail = p;
            layer.box = s.box;
            layer.options = m.options;
            layers.push_back(layer);
        }
        if (!error.empty()) {
            out.errors[owner] = error;
            continue;
        }
        for (const StitchLayer& l : layers) {
            out.layers.push_back(l);
            out.owners.push_back(owner);
        }
    }
    return out;
}

}  // namespace texstitch::app
