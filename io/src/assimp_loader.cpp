// FBX (binary and ASCII), Collada, 3DS and the other formats Assimp reads, into a Scene in the
// same scene space as a glTF file (Y up, metres; docs/formats.md). load_assimp reads as its steps:
// parse_assimp, scene_axes, read_ai_images/read_ai_materials, read_ai_nodes. Every index Assimp
// hands over (node meshes, face indices, material indices, embedded textures) is checked here
// again, so a scene that loads is one the stitch may index without checks.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include "loader_common.h"
#include "texstitch/io/files.h"
#include "texstitch/io/image_io.h"

namespace fs = std::filesystem;

namespace texstitch::io {

namespace {

glm::mat4 to_glm(const aiMatrix4x4& m) {
    // Assimp's matrices are row-major (a1..a4 the first row); glm's constructor takes columns.
    return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                     m.b4, m.c4, m.d4);
}

bool finite(const aiVector3D& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool metadata_int(const aiScene* s, const char* key, int* out) {
    if (!s->mMetaData) return false;
    std::int32_t i = 0;
    std::uint64_t u = 0;
    if (s->mMetaData->Get(std::string(key), i)) {
        *out = i;
        return true;
    }
    if (s->mMetaData->Get(std::string(key), u)) {
        *out = static_cast<int>(u);
        return true;
    }
    return false;
}

bool metadata_number(const aiScene* s, const char* key, double* out) {
    if (!s->mMetaData) return false;
    float f = 0.0f;
    double d = 0.0;
    std::int32_t i = 0;
    if (s->mMetaData->Get(std::string(key), d)) {
        *out = d;
        return true;
    }
    if (s->mMetaData->Get(std::string(key), f)) {
        *out = static_cast<double>(f);
        return true;
    }
    if (s->mMetaData->Get(std::string(key), i)) {
        *out = i;
        return true;
    }
    return false;
}

// Reads the file with Assimp: triangulated, points and lines dropped, the data structure
// validated (Assimp's own index checks), corners with identical attributes joined (Collada and
// some FBX files store every corner apart; joined, the stitch sees which UV edges two faces
// share, as it does for a glTF file, and stamps across them the same way). Returns "" or "NAME: Assimp's reason" (one line) for a
// file Assimp rejects, one larger than the limit, or one with no mesh.
std::string parse_assimp(const std::string& path, const LoadLimits& limits,
                         Assimp::Importer* importer, const aiScene** out) {
    const std::string name = file_name(path);
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec) return name + ": cannot read the file (" + ec.message() + ")";
    if (size > limits.max_file_bytes) return name + ": file is larger than the size limit";
    importer->SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                 aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* s = importer->ReadFile(
        path, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure |
                  aiProcess_JoinIdenticalVertices);
    if (!s) {
        const std::string why = first_line(importer->GetErrorString());
        return name + ": " + (why.empty() ? "not a model Assimp can read" : why);
    }
    if (!s->mRootNode || s->mNumMeshes == 0 || !s->mMeshes)
        return name + ": the scene has no triangle meshes";
    *out = s;
    return {};
}

// Scene space from the file's root space. FBX files say their axes and unit in their global
// settings (UpAxis, FrontAxis, CoordAxis with signs; UnitScaleFactor in centimetres per unit),
// which Assimp passes on as metadata and does not apply: the file's coord (right) axis becomes
// +X, its up axis +Y, its front axis +Z, and the unit is scaled to metres. Collada's <up_axis> and
// <unit> and 3DS's Z-up are applied by Assimp itself. Returns "" or an error for settings that are
// not a set of three different axes or a unit that is not a positive finite number.
std::string scene_axes(const std::string& name, const aiScene* s, bool fbx, glm::mat4* axes) {
    *axes = glm::mat4(1.0f);
    if (!fbx) return {};
    int up = 1, up_sign = 1, front = 2, front_sign = 1, coord = 0, coord_sign = 1;
    metadata_int(s, "UpAxis", &up);
    metadata_int(s, "UpAxisSign", &up_sign);
    metadata_int(s, "FrontAxis", &front);
    metadata_int(s, "FrontAxisSign", &front_sign);
    metadata_int(s, "CoordAxis", &coord);
    metadata_int(s, "CoordAxisSign", &coord_sign);
    double unit_cm = 1.0;
    metadata_number(s, "UnitScaleFactor", &unit_cm);
    const auto valid = [](int a) { return a >= 0 && a <= 2; };
    if (!valid(up) || !valid(front) || !valid(coord) || up == front || up == coord ||
        front == coord)
        return name + ": the file's axis settings (UpAxis " + std::to_string(up) + ", FrontAxis " +
               std::to_string(front) + ", CoordAxis " + std::to_string(coord) +
               ") are not three different axes";
    if (!std::isfinite(unit_cm) || unit_cm <= 0.0)
        return name + ": the file's unit (UnitScaleFactor " + std::to_string(unit_cm) +
               ") is not a positive number";
    // Rows: scene X, Y, Z as combinations of the file's axes.
    glm::mat4 m(0.0f);
    m[coord][0] = coord_sign < 0 ? -1.0f : 1.0f;
    m[up][1] = up_sign < 0 ? -1.0f : 1.0f;
    m[front][2] = front_sign < 0 ? -1.0f : 1.0f;
    m[3][3] = 1.0f;
    const float metres = static_cast<float>(unit_cm * 0.01);
    *axes = glm::scale(glm::mat4(1.0f), glm::vec3(metres)) * m;
    return {};
}

// The material's texture of `type` (its first), if it has one mapped through UVs.
struct AiTextureRef {
    std::string path;  // as the file names it
    unsigned uv_set = 0;
    aiTextureMapMode map_u = aiTextureMapMode_Wrap, map_v = aiTextureMapMode_Wrap;
};

bool texture_of(const aiMaterial* mat, aiTextureType type, AiTextureRef* out) {
    if (mat->GetTextureCount(type) == 0) return false;
    aiString p;
    aiTextureMapping mapping = aiTextureMapping_UV;
    unsigned uv = 0;
    aiTextureMapMode modes[2] = {aiTextureMapMode_Wrap, aiTextureMapMode_Wrap};
    if (mat->GetTexture(type, 0, &p, &mapping, &uv, nullptr, nullptr, modes) != AI_SUCCESS)
        return false;
    if (p.length == 0) return false;
    out->path = p.C_Str();
    out->uv_set = uv;
    out->map_u = modes[0];
    out->map_v = modes[1];
    return true;
}

Wrap wrap_of(aiTextureMapMode m) {
    switch (m) {
        case aiTextureMapMode_Clamp:
        case aiTextureMapMode_Decal:
            return Wrap::ClampToEdge;
        case aiTextureMapMode_Mirror:
            return Wrap::MirroredRepeat;
        default:
            return Wrap::Repeat;
    }
}

std::string extension_for_hint(const char* hint) {
    std::string h(hint, strnlen(hint, HINTMAXTEXTURELEN));
    for (char& c : h) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (h == "jpeg") h = "jpg";
    return h.empty() ? ".png" : "." + h;
}

// A plain file name ('/', '\', ':' made '_') not yet in *taken ("_2", "_3", ... before the
// extension), added to it.
std::string unique_name(std::string n, std::set<std::string>* taken) {
    for (char& c : n) {
        if (c == '/' || c == '\\' || c == ':') c = '_';
    }
    std::string u = n;
    for (int k = 2; taken->count(u); ++k)
        u = fs::path(n).stem().string() + "_" + std::to_string(k) + fs::path(n).extension().string();
    taken->insert(u);
    return u;
}

// The model's images, each source once, as the materials name them (read_ai_materials calls
// index_of): an embedded texture ("*N", or a name that matches an embedded texture's file name)
// by its bytes and its embedded file name; an external one by the path the file names, resolved
// relative to the model's folder, then beside the model by its file name.
class AiImages {
  public:
    AiImages(const aiScene* s, std::string path, std::vector<ModelImage>* images)
        : s_(s),
          path_(std::move(path)),
          dir_(fs::path(path_).parent_path()),
          name_(file_name(path_)),
          images_(images) {}

    // Index into *images of the texture `tex` names, or -1 with *err set (a missing file, an
    // embedded texture that does not exist or cannot be used). `what` names the slot for errors
    // ("material 'skin' base colour").
    int index_of(const std::string& tex, const std::string& what, std::string* err) {
        auto it = index_.find(tex);
        if (it != index_.end()) return it->second;
        ModelImage mi;
        const int embedded = embedded_index(tex, what, err);
        if (!err->empty()) return -1;
        if (embedded >= 0) {
            const aiTexture* t = s_->mTextures[embedded];
            if (t->mHeight != 0) {
                *err = name_ + ": " + what + " texture '" + tex +
                       "' is embedded as raw texels, which texstitch cannot write back; embed it "
                       "as a PNG or JPEG file";
                return -1;
            }
            if (!t->pcData || t->mWidth == 0) {
                *err = name_ + ": " + what + " texture '" + tex + "' is embedded without data";
                return -1;
            }
            const auto* bytes = reinterpret_cast<const std::uint8_t*>(t->pcData);
            mi.embedded.assign(bytes, bytes + t->mWidth);
            std::string fname = file_name(generic(t->mFilename.C_Str()));
            if (fname.empty() || fs::path(fname).extension().empty())
                fname = fs::path(path_).stem().string() + "_image" + std::to_string(embedded) +
                        extension_for_hint(t->achFormatHint);
            mi.name = unique_name(fname, &taken_);
        } else {
            std::string found;
            *err = resolve(tex, what, &found);
            if (!err->empty()) return -1;
            auto same = by_path_.find(found);
            if (same != by_path_.end()) {
                index_[tex] = same->second;
                return same->second;
            }
            mi.path = found;
            mi.name = unique_name(file_name(found), &taken_);
            UdimSet set;
            if (find_udim_set(found, &set)) mark_udim_set(set, &mi);
        }
        mi.used = true;
        images_->push_back(std::move(mi));
        const int index = static_cast<int>(images_->size()) - 1;
        index_[tex] = index;
        if (!images_->back().path.empty()) by_path_[images_->back().path] = index;
        return index;
    }

  private:
    // Windows separators as '/', so file names split on either.
    static std::string generic(std::string p) {
        std::replace(p.begin(), p.end(), '\\', '/');
        return p;
    }

    // The embedded texture `tex` names: "*N" (N checked against the scene's textures), or the
    // one whose file name is tex's file name; -1 for none.
    int embedded_index(const std::string& tex, const std::string& what, std::string* err) const {
        if (!s_->mTextures || s_->mNumTextures == 0) {
            if (!tex.empty() && tex[0] == '*')
                *err = name_ + ": " + what + " refers to embedded texture " + tex +
                       ", but the file embeds none";
            return -1;
        }
        if (!tex.empty() && tex[0] == '*') {
            char* end = nullptr;
            const long n = std::strtol(tex.c_str() + 1, &end, 10);
            if (end == tex.c_str() + 1 || *end != '\0' || n < 0 ||
                n >= static_cast<long>(s_->mNumTextures) || !s_->mTextures[n]) {
                *err = name_ + ": " + what + " refers to embedded texture " + tex + ", but the file " +
                       "embeds " + std::to_string(s_->mNumTextures);
                return -1;
            }
            return static_cast<int>(n);
        }
        const std::string want = file_name(generic(tex));
        for (unsigned i = 0; i < s_->mNumTextures; ++i) {
            const aiTexture* t = s_->mTextures[i];
            if (t && !want.empty() && file_name(generic(t->mFilename.C_Str())) == want)
                return static_cast<int>(i);
        }
        return -1;
    }

    // The file `tex` names: relative to the model's folder (or absolute), then beside the model
    // by its file name. Returns "" or an error naming the path and where it was looked for.
    std::string resolve(const std::string& tex, const std::string& what, std::string* found) const {
        const std::string g = generic(uri_decode(tex));
        const fs::path named(g.rfind("file://", 0) == 0 ? g.substr(7) : g);
        std::vector<fs::path> tries;
        tries.push_back(named.is_absolute() ? named : dir_ / named);
        if (!named.filename().empty()) tries.push_back(dir_ / named.filename());
        for (const fs::path& p : tries) {
            std::error_code ec;
            UdimSet set;
            if (fs::is_regular_file(p, ec) ||
                (p.filename().string().find("<UDIM>") != std::string::npos &&
                 find_udim_set(p.string(), &set))) {
                *found = p.lexically_normal().string();
                return {};
            }
        }
        std::string looked = tries[0].lexically_normal().string();
        if (tries.size() > 1 && tries[1] != tries[0])
            looked += " or " + tries[1].lexically_normal().string();
        return name_ + ": " + what + " texture '" + tex + "' not found (looked for " + looked + ")";
    }

    const aiScene* s_;
    std::string path_;
    fs::path dir_;
    std::string name_;
    std::vector<ModelImage>* images_;
    std::map<std::string, int> index_;
    std::map<std::string, int> by_path_;
    std::set<std::string> taken_;
};

// Which of Assimp's texture slots feed which of texstitch's channels, first match winning:
// base colour (BASE_COLOR, DIFFUSE), normal (NORMALS, NORMAL_CAMERA), height (HEIGHT, which FBX
// bump maps become, then DISPLACEMENT), metallicRoughness (roughness, else metalness: texstitch's
// channel is one image; a separate second one is left with a warning), occlusion
// (AMBIENT_OCCLUSION, LIGHTMAP), emissive (EMISSION_COLOR, EMISSIVE).
struct SlotRule {
    Channel channel;
    const char* label;
    std::vector<aiTextureType> types;
};

const std::vector<SlotRule>& slot_rules() {
    static const std::vector<SlotRule> rules = {
        {Channel::BaseColor, "base colour", {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}},
        {Channel::Normal, "normal", {aiTextureType_NORMALS, aiTextureType_NORMAL_CAMERA}},
        {Channel::Height, "bump", {aiTextureType_HEIGHT, aiTextureType_DISPLACEMENT}},
        {Channel::MetallicRoughness,
         "roughness",
         {aiTextureType_DIFFUSE_ROUGHNESS, aiTextureType_METALNESS}},
        {Channel::Occlusion,
         "ambient occlusion",
         {aiTextureType_AMBIENT_OCCLUSION, aiTextureType_LIGHTMAP}},
        {Channel::Emissive, "emissive", {aiTextureType_EMISSION_COLOR, aiTextureType_EMISSIVE}},
    };
    return rules;
}

// One Material per Assimp material, in the file's order: its name, base colour factor (BASE_COLOR,
// else the diffuse colour) and each channel's texture (slot_rules) through *images. Textures
// mapped other than through UVs are left with a warning. Returns "" or the first texture's error.
std::string read_ai_materials(const std::string& name, const aiScene* s, AiImages* images,
                              std::vector<Material>* materials,
                              std::vector<std::string>* warnings) {
    if (!s->mMaterials && s->mNumMaterials > 0) return name + ": the materials are missing";
    for (unsigned i = 0; i < s->mNumMaterials; ++i) {
        const aiMaterial* am = s->mMaterials[i];
        Material mat;
        if (!am) {
            materials->push_back(mat);
            continue;
        }
        aiString n;
        if (am->Get(AI_MATKEY_NAME, n) == AI_SUCCESS) mat.name = n.C_Str();
        if (mat.name.empty()) mat.name = "material " + std::to_string(i);
        aiColor4D c;
        if (am->Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS ||
            am->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
            if (std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b))
                mat.base_color_factor = glm::vec4(c.r, c.g, c.b, 1.0f);
        }
        for (const SlotRule& rule : slot_rules()) {
            AiTextureRef ref;
            std::vector<aiTextureType> found;
            for (aiTextureType t : rule.types) {
                AiTextureRef r;
                if (texture_of(am, t, &r)) {
                    if (found.empty()) ref = r;
                    found.push_back(t);
                }
            }
            if (found.empty()) continue;
            aiTextureMapping mapping = aiTextureMapping_UV;
            aiString ignored;
            am->GetTexture(found[0], 0, &ignored, &mapping);
            if (mapping != aiTextureMapping_UV) {
                warnings->push_back(name + ": material '" + mat.name + "' " + rule.label +
                                    " texture '" + ref.path +
                                    "' is not mapped through UVs; texstitch leaves it alone");
                continue;
            }
            const std::string what = "material '" + mat.name + "' " + rule.label;
            std::string err;
            const int image = images->index_of(ref.path, what, &err);
            if (!err.empty()) return err;
            TextureBinding& b = mat.channels[static_cast<int>(rule.channel)];
            b.image = image;
            b.uv_set = static_cast<int>(ref.uv_set);
            b.wrap_s = wrap_of(ref.map_u);
            b.wrap_t = wrap_of(ref.map_v);
            if (rule.channel == Channel::MetallicRoughness && found.size() > 1) {
                AiTextureRef metal;
                texture_of(am, found[1], &metal);
                if (metal.path != ref.path)
                    warnings->push_back(name + ": material '" + mat.name + "' has separate " +
                                        "roughness and metallic textures; texstitch stitches " +
                                        "into the roughness one ('" + ref.path + "')");
            }
        }
        materials->push_back(std::move(mat));
    }
    return {};
}

// Mesh `index` of the file as a Primitive in scene space, posed by `world`: its triangles (faces
// that are not triangles skipped, every index checked against the vertex count), positions,
// normals when it has them, every UV channel flipped to the contract's top-left origin. A skinned
// mesh keeps the vertices the file stores, which are its bind pose. Returns "" or an error naming
// the mesh.
std::string read_ai_mesh(const std::string& name, const aiScene* s, unsigned index,
                         const glm::mat4& world, const std::vector<Material>& materials,
                         Primitive* out) {
    const aiMesh* m = s->mMeshes[index];
    const std::string label =
        "mesh '" + (m && m->mName.length ? std::string(m->mName.C_Str()) : std::to_string(index)) +
        "'";
    if (!m || !m->mVertices || m->mNumVertices == 0)
        return name + ": " + label + " has no vertices";
    out->name = label;
    if (m->mMaterialIndex >= materials.size() && !materials.empty())
        return name + ": " + label + " refers to material " + std::to_string(m->mMaterialIndex) +
               ", which does not exist";
    out->material = materials.empty() ? -1 : static_cast<int>(m->mMaterialIndex);
    const std::size_t n = m->mNumVertices;
    const glm::mat3 normal_xf = glm::transpose(glm::inverse(glm::mat3(world)));
    out->positions.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const aiVector3D& v = m->mVertices[k];
        if (!finite(v))
            return name + ": " + label + " has a vertex that is not a finite number";
        out->positions[k] = glm::vec3(world * glm::vec4(v.x, v.y, v.z, 1.0f));
    }
    if (m->mNormals) {
        out->normals.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            const aiVector3D& v = m->mNormals[k];
            const glm::vec3 wn = finite(v) ? normal_xf * glm::vec3(v.x, v.y, v.z) : glm::vec3(0.0f);
            const float len = glm::length(wn);
            out->normals[k] = len > 0.0f ? wn / len : glm::vec3(0.0f, 0.0f, 1.0f);
        }
    }
    for (unsigned set = 0; set < AI_MAX_NUMBER_OF_TEXTURECOORDS && m->mTextureCoords[set]; ++set) {
        if (m->mNumUVComponents[set] < 2) break;
        std::vector<glm::vec2> uv(n);
        for (std::size_t k = 0; k < n; ++k) {
            const aiVector3D& t = m->mTextureCoords[set][k];
            if (!std::isfinite(t.x) || !std::isfinite(t.y))
                return name + ": " + label + " has a texture coordinate that is not a finite number";
            uv[k] = {t.x, 1.0f - t.y};
        }
        out->uv_sets.push_back(std::move(uv));
    }
    if (!m->mFaces && m->mNumFaces > 0) return name + ": " + label + " has no faces";
    out->indices.reserve(static_cast<std::size_t>(m->mNumFaces) * 3);
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3 || !face.mIndices) continue;
        for (unsigned c = 0; c < 3; ++c) {
            if (face.mIndices[c] >= n)
                return name + ": " + label + " face " + std::to_string(f) + " uses vertex " +
                       std::to_string(face.mIndices[c]) + ", out of range for its " +
                       std::to_string(n) + " vertices";
        }
        out->indices.insert(out->indices.end(),
                            {face.mIndices[0], face.mIndices[1], face.mIndices[2]});
    }
    // A mirroring transform turns the winding around; keep geometric normals outward.
    if (glm::determinant(glm::mat3(world)) < 0.0f) {
        for (std::size_t t = 0; t + 2 < out->indices.size(); t += 3)
            std::swap(out->indices[t + 1], out->indices[t + 2]);
    }
    if (out->material >= 0) {
        const Material& mat = materials[static_cast<std::size_t>(out->material)];
        for (int c = 0; c < kChannelCount; ++c) {
            const TextureBinding& b = mat.channels[static_cast<std::size_t>(c)];
            if (b.image >= 0 && b.uv_set >= static_cast<int>(out->uv_sets.size()))
                return name + ": " + label + " has no UV channel " + std::to_string(b.uv_set) +
                       ", which material '" + mat.name + "' samples for " +
                       channel_name(static_cast<Channel>(c));
        }
    }
    return {};
}

// Every mesh of every node, depth first from the root, posed by `axes` times the node's world
// matrix, into scene->primitives (read_ai_mesh). A node naming a mesh that does not exist, a node
// graph deeper than 1000, and more than limits.max_triangles triangles are errors.
std::string read_ai_nodes(const std::string& name, const aiScene* s, const glm::mat4& axes,
                          const LoadLimits& limits, Scene* scene) {
    struct Item {
        const aiNode* node;
        glm::mat4 parent;
        int depth;
    };
    std::vector<Item> stack = {{s->mRootNode, axes, 0}};
    std::uint64_t triangles = 0;
    while (!stack.empty()) {
        const Item it = stack.back();
        stack.pop_back();
        if (it.depth > 1000) return name + ": the node hierarchy is deeper than 1000";
        const glm::mat4 world = it.parent * to_glm(it.node->mTransformation);
        for (unsigned k = 0; k < it.node->mNumMeshes; ++k) {
            const unsigned mi = it.node->mMeshes ? it.node->mMeshes[k] : s->mNumMeshes;
            if (mi >= s->mNumMeshes)
                return name + ": node '" + it.node->mName.C_Str() + "' refers to mesh " +
                       std::to_string(mi) + ", which does not exist";
            Primitive prim;
            std::string err = read_ai_mesh(name, s, mi, world, scene->materials, &prim);
            if (!err.empty()) return err;
            if (prim.indices.empty()) continue;
            triangles += prim.indices.size() / 3;
            if (triangles > limits.max_triangles)
                return name + ": more than " + std::to_string(limits.max_triangles) + " triangles";
            scene->primitives.push_back(std::move(prim));
        }
        for (unsigned c = it.node->mNumChildren; c-- > 0;) {
            if (it.node->mChildren && it.node->mChildren[c])
                stack.push_back({it.node->mChildren[c], world, it.depth + 1});
        }
    }
    return {};
}

}  // namespace

bool assimp_reads(const std::string& path) {
    Assimp::Importer importer;
    return importer.IsExtensionSupported(lower_extension(path));
}

std::string load_assimp(const std::string& path, Model* out, const LoadLimits& limits) {
    const std::string name = file_name(path);
    Assimp::Importer importer;
    const aiScene* s = nullptr;
    std::string err = parse_assimp(path, limits, &importer, &s);
    if (!err.empty()) return err;
    Model model;
    model.path = path;
    Scene& scene = model.scene;
    glm::mat4 axes;
    err = scene_axes(name, s, lower_extension(path) == ".fbx", &axes);
    if (!err.empty()) return err;
    AiImages images(s, path, &model.images);
    err = read_ai_materials(name, s, &images, &scene.materials, &model.warnings);
    if (err.empty()) err = read_ai_nodes(name, s, axes, limits, &scene);
    if (!err.empty()) return err;
    if (scene.primitives.empty()) return name + ": the scene has no triangle meshes";
    const bool any_uv = std::any_of(scene.primitives.begin(), scene.primitives.end(),
                                    [](const Primitive& p) { return !p.uv_sets.empty(); });
    if (!any_uv)
        return name + ": no mesh has texture coordinates, so there is no texture to stitch into";
    err = finish_images(name, &model, limits);
    if (!err.empty()) return err;
    *out = std::move(model);
    return {};
}

}  // namespace texstitch::io
