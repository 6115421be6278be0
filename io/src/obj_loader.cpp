// Wavefront OBJ + MTL into a Scene through tinyobjloader. OBJ has v up in its texture coordinates;
// they are flipped on load to the contract's top-left origin.
#include <tiny_obj_loader.h>

#include <filesystem>
#include <map>

#include "loader_common.h"
#include "texstitch/io/files.h"

namespace fs = std::filesystem;

namespace texstitch::io {

namespace {

// The OBJ's images, each file once: `tex` (a map_* name from the MTL, relative to the OBJ's
// folder `dir`) as an index into *images, appended (marked used) the first time it is
// named. An empty name is no image (-1).
class ObjImages {
  public:
    ObjImages(std::string dir, std::vector<ModelImage>* images)
        : dir_(std::move(dir)), images_(images) {}

    int index_of(const std::string& tex) {
        if (tex.empty()) return -1;
        const std::string full = (fs::path(dir_) / tex).lexically_normal().string();
        auto it = index_.find(full);
        if (it != index_.end()) return it->second;
        ModelImage mi;
        mi.path = full;
        mi.name = fs::path(tex).filename().string();
        mi.used = true;
        UdimSet set;
        if (find_udim_set(full, &set)) mark_udim_set(set, &mi);
        images_->push_back(mi);
        const int index = static_cast<int>(images_->size()) - 1;
        index_[full] = index;
        return index;
    }

  private:
    std::string dir_;
    std::vector<ModelImage>* images_;
    std::map<std::string, int> index_;
};

// One Material per MTL material, in the file's order, its maps as images (ObjImages): map_Kd is
// the base colour (without it, Kd is the base colour factor), norm the normal map, bump the
// height map unless it is an RGB image with no norm beside it (many exporters write a normal map
// there; an image whose header cannot be read counts as RGB), disp the height map when bump is
// none, map_Ke the emissive map.
void read_obj_materials(const std::vector<tinyobj::material_t>& mtl, const std::string& dir,
                        ObjImages* images, std::vector<Material>* materials) {
    for (const tinyobj::material_t& m : mtl) {
        Material mat;
        mat.name = m.name;
        // With a diffuse map, OBJ viewers show the map as it is; without one, Kd.
        if (m.diffuse_texname.empty())
            mat.base_color_factor = glm::vec4(m.diffuse[0], m.diffuse[1], m.diffuse[2], 1.0f);
        mat.channels[static_cast<int>(Channel::BaseColor)].image =
            images->index_of(m.diffuse_texname);
        std::string normal = m.normal_texname, height = m.bump_texname;
        if (normal.empty() && !height.empty()) {
            ImageFileInfo info;
            if (!read_image_info((fs::path(dir) / height).string(), &info).empty() ||
                info.channels >= 3) {
                normal = height;
                height.clear();
            }
        }
        if (height.empty()) height = m.displacement_texname;
        mat.channels[static_cast<int>(Channel::Normal)].image = images->index_of(normal);
        mat.channels[static_cast<int>(Channel::Height)].image = images->index_of(height);
        mat.channels[static_cast<int>(Channel::Emissive)].image =
            images->index_of(m.emissive_texname);
        materials->push_back(mat);
    }
}

// Every triangle of every shape into scene->primitives, one Primitive per shape and material
// (material ids the MTL does not have become -1), unwelded: three vertices per triangle, `vt`
// flipped to the contract's top-left origin (a corner without one gets uv (0, 0)), normals kept
// only when every corner has one. Faces that are not triangles are skipped. *any_uv says whether
// any corner had a `vt`. Returns "" or an error for a face whose vertex does not exist, or more
// than limits.max_triangles triangles.
std::string read_obj_shapes(const std::string& name, const tinyobj::ObjReader& reader,
                            const LoadLimits& limits, Scene* scene, bool* any_uv) {
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    std::uint64_t triangles = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const tinyobj::mesh_t& mesh = shape.mesh;
        std::map<int, Primitive> by_material;
        std::size_t offset = 0;
        for (std::size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
            const unsigned fv = mesh.num_face_vertices[f];
            if (fv != 3) {
                offset += fv;
                continue;
            }
            int mat_id = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
            if (mat_id >= static_cast<int>(scene->materials.size())) mat_id = -1;
            Primitive& prim = by_material[mat_id];
            if (prim.uv_sets.empty()) {
                prim.uv_sets.resize(1);
                prim.material = mat_id;
                prim.name = "shape '" + shape.name + "'";
            }
            for (unsigned k = 0; k < 3; ++k) {
                const tinyobj::index_t idx = mesh.indices[offset + k];
                if (idx.vertex_index < 0 ||
                    static_cast<std::size_t>(idx.vertex_index) * 3 + 2 >= attrib.vertices.size()) {
                    return name + ": face " + std::to_string(f) + " of shape '" + shape.name +
                           "' uses a vertex that does not exist";
                }
                const auto vi = static_cast<std::size_t>(idx.vertex_index);
                prim.positions.emplace_back(attrib.vertices[vi * 3], attrib.vertices[vi * 3 + 1],
                                            attrib.vertices[vi * 3 + 2]);
                if (idx.normal_index >= 0 &&
                    static_cast<std::size_t>(idx.normal_index) * 3 + 2 < attrib.normals.size()) {
                    const auto ni = static_cast<std::size_t>(idx.normal_index);
                    prim.normals.emplace_back(attrib.normals[ni * 3], attrib.normals[ni * 3 + 1],
                                              attrib.normals[ni * 3 + 2]);
                }
                glm::vec2 uv(0.0f);
                if (idx.texcoord_index >= 0 &&
                    static_cast<std::size_t>(idx.texcoord_index) * 2 + 1 <
                        attrib.texcoords.size()) {
                    const auto ti = static_cast<std::size_t>(idx.texcoord_index);
                    uv = {attrib.texcoords[ti * 2], 1.0f - attrib.texcoords[ti * 2 + 1]};
                    *any_uv = true;
                }
                prim.uv_sets[0].push_back(uv);
                prim.indices.push_back(static_cast<std::uint32_t>(prim.positions.size() - 1));
            }
            offset += 3;
        }
        for (auto& [mat_id, prim] : by_material) {
            if (prim.normals.size() != prim.positions.size()) prim.normals.clear();
            triangles += prim.indices.size() / 3;
            scene->primitives.push_back(std::move(prim));
        }
        if (triangles > limits.max_triangles)
            return name + ": more than " + std::to_string(limits.max_triangles) + " triangles";
    }
    return {};
}

}  // namespace

std::string load_obj(const std::string& path, Model* out, const LoadLimits& limits) {
    const std::string name = file_name(path);
    std::error_code ec;
    if (fs::file_size(path, ec) > limits.max_file_bytes)
        return name + ": file is larger than the size limit";
    const std::string dir = fs::path(path).parent_path().string();
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = dir;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config)) {
        return name + ": " +
               first_line(reader.Error().empty() ? "not a valid OBJ file" : reader.Error());
    }
    Model model;
    model.path = path;
    if (!reader.Warning().empty())
        model.warnings.push_back(name + ": " + first_line(reader.Warning()));
    Scene& scene = model.scene;
    ObjImages images(dir, &model.images);
    read_obj_materials(reader.GetMaterials(), dir, &images, &scene.materials);
    bool any_uv = false;
    std::string err = read_obj_shapes(name, reader, limits, &scene, &any_uv);
    if (!err.empty()) return err;
    if (scene.primitives.empty()) return name + ": the file has no triangle faces";
    if (!any_uv)
        return name +
               ": no face has texture coordinates (vt), so there is no texture to stitch into";
    err = finish_images(name, &model, limits);
    if (!err.empty()) return err;
    *out = std::move(model);
    return {};
}

}  // namespace texstitch::io
