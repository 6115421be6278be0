// UDIM tile sets: one texture per UV tile (skin.1001.png, skin.1002.png, ...), each tile its own
// image to the stitch module, every primitive that samples a set split into one primitive per
// tile with its UVs offset into the tile's 0..1 square (docs/formats.md).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include "loader_common.h"
#include "texstitch/io/files.h"

namespace fs = std::filesystem;

namespace texstitch::io {

namespace {

constexpr const char* kToken = "<UDIM>";

// A tile number 1001..1999 at `at` in `name`: four digits.
int tile_at(const std::string& name, std::size_t at) {
    if (at + 4 > name.size()) return 0;
    int n = 0;
    for (std::size_t k = at; k < at + 4; ++k) {
        if (!std::isdigit(static_cast<unsigned char>(name[k]))) return 0;
        n = n * 10 + (name[k] - '0');
    }
    return n >= 1001 && n <= 1999 ? n : 0;
}

// Every file in `dir` named prefix + NNNN + suffix with NNNN a tile number, ascending.
std::vector<std::pair<int, std::string>> list_tiles(const fs::path& dir, const std::string& prefix,
                                                    const std::string& suffix) {
    std::vector<std::pair<int, std::string>> tiles;
    std::error_code ec;
    for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string n = it->path().filename().string();
        if (n.size() != prefix.size() + 4 + suffix.size() || n.compare(0, prefix.size(), prefix) ||
            n.compare(prefix.size() + 4, suffix.size(), suffix))
            continue;
        const int tile = tile_at(n, prefix.size());
        std::error_code fe;
        if (tile && fs::is_regular_file(it->path(), fe))
            tiles.emplace_back(tile, (dir / n).lexically_normal().string());
    }
    std::sort(tiles.begin(), tiles.end());
    return tiles;
}

struct TileKey {
    int material;
    int tile;
    bool operator<(const TileKey& o) const {
        return material != o.material ? material < o.material : tile < o.tile;
    }
};

}  // namespace

bool find_udim_set(const std::string& path, UdimSet* out) {
    const fs::path p(path);
    const fs::path dir = p.parent_path();
    const std::string name = p.filename().string();
    std::string prefix, suffix;
    const std::size_t token = name.find(kToken);
    if (token != std::string::npos) {
        prefix = name.substr(0, token);
        suffix = name.substr(token + std::string(kToken).size());
    } else {
        // name.NNNN.ext: the last four digits between dots that are a tile number.
        std::size_t at = std::string::npos;
        for (std::size_t k = 0; k + 5 < name.size(); ++k) {
            if (name[k] == '.' && name[k + 5] == '.' && tile_at(name, k + 1)) at = k + 1;
        }
        if (at == std::string::npos) return false;
        prefix = name.substr(0, at);
        suffix = name.substr(at + 4);
    }
    auto tiles = list_tiles(dir, prefix, suffix);
    // A numbered file alone is a plain texture; a set needs a sibling. <UDIM> needs one tile.
    if (tiles.empty() || (token == std::string::npos && tiles.size() < 2)) return false;
    out->name = prefix + kToken + suffix;
    out->pattern = (dir / out->name).string();
    out->tiles = std::move(tiles);
    return true;
}

void mark_udim_set(const UdimSet& set, ModelImage* image) {
    image->path = set.tiles.front().second;
    image->name = file_name(set.tiles.front().second);
    image->udim_tile = -1;  // a set, not yet expanded into its tiles
    image->udim_set = set.pattern;
}

std::string expand_udim_sets(const std::string& model_name, Model* model) {
    Scene& scene = model->scene;
    // Each set's tiles as image indices: the set's own index is its first tile.
    std::map<int, std::map<int, int>> tiles_of;  // set image -> tile -> image
    const std::size_t original = model->images.size();
    for (std::size_t i = 0; i < original; ++i) {
        if (model->images[i].udim_tile != -1) continue;
        UdimSet set;
        if (!find_udim_set(model->images[i].udim_set, &set))
            return model_name + ": texture " + model->images[i].udim_set +
                   ": no UDIM tile files found";
        for (std::size_t k = 0; k < set.tiles.size(); ++k) {
            ModelImage tile;
            tile.path = set.tiles[k].second;
            tile.name = file_name(tile.path);
            tile.used = true;
            tile.udim_tile = set.tiles[k].first;
            tile.udim_set = set.name;
            if (k == 0) {
                model->images[i] = tile;
                tiles_of[static_cast<int>(i)][tile.udim_tile] = static_cast<int>(i);
            } else {
                model->images.push_back(tile);
                tiles_of[static_cast<int>(i)][tile.udim_tile] =
                    static_cast<int>(model->images.size()) - 1;
            }
        }
    }
    if (tiles_of.empty()) return {};

    std::map<TileKey, int> material_for;  // (material, tile) -> the tile's material copy
    std::vector<Primitive> out;
    std::size_t crossing = 0;
    std::map<int, bool> missing_warned;
    for (Primitive& prim : scene.primitives) {
        const int m = prim.material;
        int split_set = -1;  // the uv set the first tiled channel samples
        if (m >= 0 && m < static_cast<int>(scene.materials.size())) {
            for (const TextureBinding& b : scene.materials[static_cast<std::size_t>(m)].channels) {
                if (tiles_of.count(b.image)) {
                    split_set = b.uv_set;
                    break;
                }
            }
        }
        if (split_set < 0 || split_set >= static_cast<int>(prim.uv_sets.size())) {
            out.push_back(std::move(prim));
            continue;
        }
        const std::vector<glm::vec2>& uv = prim.uv_sets[static_cast<std::size_t>(split_set)];
        // Triangles by tile.
        std::map<int, std::vector<std::size_t>> by_tile;
        for (std::size_t t = 0; t + 2 < prim.indices.size(); t += 3) {
            glm::vec2 c(0.0f);
            glm::ivec2 first(0);
            bool same = true;
            for (int k = 0; k < 3; ++k) {
                const glm::vec2 q = uv[prim.indices[t + static_cast<std::size_t>(k)]];
                c += q / 3.0f;
                // v up as stored in the file: v_file = 1 - v.
                const glm::ivec2 cell(static_cast<int>(std::floor(q.x)),
                                      static_cast<int>(std::floor(1.0f - q.y)));
                if (k == 0) first = cell;
                same = same && cell == first;
            }
            const float cu = std::floor(c.x), cv = std::floor(1.0f - c.y);
            if (!(cu >= 0.0f && cu < 10.0f && cv >= 0.0f && cv < 100.0f))
                return model_name + ": " + prim.name + " has UVs at (" + std::to_string(c.x) +
                       ", " + std::to_string(1.0f - c.y) +
                       "), outside the UDIM tiles (u 0..10, v 0..100)";
            if (!same) {
                // Corners exactly on the tile's far border (u = 1 of tile 1001) count as inside.
                bool inside = true;
                for (int k = 0; k < 3; ++k) {
                    const glm::vec2 q = uv[prim.indices[t + static_cast<std::size_t>(k)]];
                    inside = inside && q.x >= cu && q.x <= cu + 1.0f && 1.0f - q.y >= cv &&
                             1.0f - q.y <= cv + 1.0f;
                }
                if (!inside) ++crossing;
            }
            const int tile = 1001 + static_cast<int>(cu) + 10 * static_cast<int>(cv);
            by_tile[tile].push_back(t);
        }
        for (const auto& [tile, tris] : by_tile) {
            const int u_off = (tile - 1001) % 10, v_off = (tile - 1001) / 10;
            auto mit = material_for.find({m, tile});
            if (mit == material_for.end()) {
                Material copy = scene.materials[static_cast<std::size_t>(m)];
                copy.name += " (tile " + std::to_string(tile) + ")";
                for (TextureBinding& b : copy.channels) {
                    auto set = tiles_of.find(b.image);
                    if (set == tiles_of.end()) continue;
                    auto t = set->second.find(tile);
                    if (t == set->second.end()) {
                        if (!missing_warned[tile * 1000 + set->first]) {
                            model->warnings.push_back(
                                model_name + ": " +
                                model->images[static_cast<std::size_t>(set->first)].udim_set +
                                " has no file for tile " + std::to_string(tile) +
                                ", which faces use; nothing is stitched there");
                            missing_warned[tile * 1000 + set->first] = true;
                        }
                        b.image = -1;
                    } else {
                        b.image = t->second;
                    }
                    // A tile is its own image: sampling stops at its border.
                    b.wrap_s = b.wrap_t = Wrap::ClampToEdge;
                }
                scene.materials.push_back(std::move(copy));
                mit = material_for.emplace(TileKey{m, tile},
                                           static_cast<int>(scene.materials.size()) - 1)
                          .first;
            }
            Primitive part;
            part.name = prim.name + " tile " + std::to_string(tile);
            part.material = mit->second;
            part.uv_sets.resize(prim.uv_sets.size());
            std::map<std::uint32_t, std::uint32_t> remap;
            for (std::size_t t : tris) {
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t v = prim.indices[t + static_cast<std::size_t>(k)];
                    auto [it, fresh] =
                        remap.emplace(v, static_cast<std::uint32_t>(part.positions.size()));
                    if (fresh) {
                        part.positions.push_back(prim.positions[v]);
                        if (!prim.normals.empty()) part.normals.push_back(prim.normals[v]);
                        for (std::size_t s = 0; s < prim.uv_sets.size(); ++s) {
                            glm::vec2 q = prim.uv_sets[s][v];
                            // u - u_off, and v_file - v_off in the top-left convention.
                            if (static_cast<int>(s) == split_set)
                                q = {q.x - static_cast<float>(u_off),
                                     q.y + static_cast<float>(v_off)};
                            part.uv_sets[s].push_back(q);
                        }
                    }
                    part.indices.push_back(it->second);
                    if (!prim.corner_tangents.empty())
                        part.corner_tangents.push_back(
                            prim.corner_tangents[t + static_cast<std::size_t>(k)]);
                }
            }
            out.push_back(std::move(part));
        }
    }
    scene.primitives = std::move(out);
    if (crossing > 0)
        model->warnings.push_back(model_name + ": " + std::to_string(crossing) +
                                  " triangles cross a UDIM tile border; each is stitched in the "
                                  "tile of its centre only");
    return {};
}

}  // namespace texstitch::io
