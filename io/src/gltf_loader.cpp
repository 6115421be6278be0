// glTF 2.0 (.gltf and .glb) into a Scene: the default scene in its rest pose, every accessor read
// bounds-checked, images captured undecoded so that OpenImageIO reads them later.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <glm/gtc/type_ptr.hpp>

#include "loader_common.h"
#include "texstitch/io/files.h"
#include "texstitch/io/image_io.h"

namespace fs = std::filesystem;

namespace texstitch::io {

namespace {

struct ImageCapture {
    std::map<int, std::vector<std::uint8_t>> bytes;
};

bool capture_image(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                   const unsigned char* bytes, int size, void* user) {
    auto* capture = static_cast<ImageCapture*>(user);
    // tinygltf 2.7 hands an image in a buffer view over without checking that the view lies in
    // its buffer; those bytes are copied after the load, bounds-checked (load_gltf).
    if (image->bufferView < 0 && bytes && size > 0)
        capture->bytes[index].assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

int component_size(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        case TINYGLTF_COMPONENT_TYPE_DOUBLE:
            return 8;
    }
    return 0;
}

int component_count(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        case TINYGLTF_TYPE_MAT2:
            return 4;
        case TINYGLTF_TYPE_MAT3:
            return 9;
        case TINYGLTF_TYPE_MAT4:
            return 16;
    }
    return 0;
}

double read_component(const std::uint8_t* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            std::int8_t v;
            std::memcpy(&v, p, 1);
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? p[0] / 255.0 : p[0];
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_INT: {
            std::int32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float v;
            std::memcpy(&v, p, 4);
            return static_cast<double>(v);
        }
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: {
            double v;
            std::memcpy(&v, p, 8);
            return v;
        }
    }
    return 0.0;
}

class GltfReader {
  public:
    GltfReader(const tinygltf::Model& m, std::string name, const LoadLimits& limits)
        : m_(m), name_(std::move(name)), limits_(limits) {}

    // Checks that `count` elements of `elem` bytes at `stride`, starting at byte `offset` of
    // buffer view `view`, lie inside the view and its buffer. Returns the first byte.
    std::string locate(int view, std::uint64_t offset, std::uint64_t count, std::uint64_t elem,
                       std::uint64_t stride, const std::string& what,
                       const std::uint8_t** first) const {
        if (view < 0 || view >= static_cast<int>(m_.bufferViews.size())) {
            return name_ + ": " + what + " refers to buffer view " + std::to_string(view) +
                   ", which does not exist";
        }
        const tinygltf::BufferView& bv = m_.bufferViews[static_cast<std::size_t>(view)];
        if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m_.buffers.size())) {
            return name_ + ": buffer view " + std::to_string(view) + " refers to a missing buffer";
        }
        const tinygltf::Buffer& buf = m_.buffers[static_cast<std::size_t>(bv.buffer)];
        if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset) {
            return name_ + ": buffer view " + std::to_string(view) +
                   " reaches past the end of buffer " + std::to_string(bv.buffer) +
                   (buf.data.empty() ? " (the buffer is missing or empty)" : "");
        }
        if (count > 0) {
            const std::uint64_t last = offset + (count - 1) * stride + elem;
            if (stride < elem ||
                (count - 1) > (UINT64_MAX - elem - offset) / std::max<std::uint64_t>(stride, 1) ||
                last > bv.byteLength) {
                return name_ + ": " + what + " reads past the end of buffer view " +
                       std::to_string(view);
            }
        }
        *first = buf.data.data() + bv.byteOffset + offset;
        return {};
    }

    // Reads accessor `index` as doubles, `comps` per element (it must have exactly that many).
    std::string read(int index, int comps, const std::string& what,
                     std::vector<double>* out) const {
        if (index < 0 || index >= static_cast<int>(m_.accessors.size())) {
            return name_ + ": " + what + " refers to accessor " + std::to_string(index) +
                   ", which does not exist";
        }
        const tinygltf::Accessor& a = m_.accessors[static_cast<std::size_t>(index)];
        const std::string label = what + " (accessor " + std::to_string(index) + ")";
        const int csize = component_size(a.componentType);
        const int ccount = component_count(a.type);
        if (csize == 0 || ccount == 0)
            return name_ + ": " + label + " has an unknown component type";
        if (ccount != comps) {
            return name_ + ": " + label + " has " + std::to_string(ccount) +
                   " components, expected " + std::to_string(comps);
        }
        if (a.count > limits_.max_triangles * 3)
            return name_ + ": " + label + " has an absurd count (" + std::to_string(a.count) + ")";
        const std::uint64_t elem = static_cast<std::uint64_t>(csize) * ccount;
        out->assign(a.count * static_cast<std::size_t>(comps), 0.0);
        if (a.bufferView >= 0) {
            if (a.bufferView >= static_cast<int>(m_.bufferViews.size())) {
                return name_ + ": " + label + " refers to buffer view " +
                       std::to_string(a.bufferView) + ", which does not exist";
            }
            const tinygltf::BufferView& bv = m_.bufferViews[static_cast<std::size_t>(a.bufferView)];
            const std::uint64_t stride = bv.byteStride > 0 ? bv.byteStride : elem;
            const std::uint8_t* p = nullptr;
            std::string err = locate(a.bufferView, a.byteOffset, a.count, elem, stride, label, &p);
            if (!err.empty()) return err;
            for (std::size_t i = 0; i < a.count; ++i) {
                for (int c = 0; c < comps; ++c) {
                    (*out)[i * comps + c] =
                        read_component(p + i * stride + static_cast<std::size_t>(c) * csize,
                                       a.componentType, a.normalized);
                }
            }
        }
        if (a.sparse.isSparse) {
            const auto& sp = a.sparse;
            if (sp.count < 0 || static_cast<std::size_t>(sp.count) > a.count)
                return name_ + ": " + label + " has a bad sparse count";
            const int isize = component_size(sp.indices.componentType);
            if (isize == 0 || isize > 4)
                return name_ + ": " + label + " has a bad sparse index type";
            const std::uint8_t *ip = nullptr, *vp = nullptr;
            std::string err =
                locate(sp.indices.bufferView, static_cast<std::uint64_t>(sp.indices.byteOffset),
                       static_cast<std::uint64_t>(sp.count), static_cast<std::uint64_t>(isize),
                       static_cast<std::uint64_t>(isize), label + " sparse indices", &ip);
            if (err.empty())
                err = locate(sp.values.bufferView, static_cast<std::uint64_t>(sp.values.byteOffset),
                             static_cast<std::uint64_t>(sp.count), elem, elem,
                             label + " sparse values", &vp);
            if (!err.empty()) return err;
            for (int k = 0; k < sp.count; ++k) {
                const auto target = static_cast<std::uint64_t>(read_component(
                    ip + static_cast<std::size_t>(k) * isize, sp.indices.componentType, false));
                if (target >= a.count)
                    return name_ + ": " + label + " sparse index " + std::to_string(target) +
                           " is out of range";
                for (int c = 0; c < comps; ++c) {
                    (*out)[target * comps + c] =
                        read_component(vp + static_cast<std::size_t>(k) * elem +
                                           static_cast<std::size_t>(c) * csize,
                                       a.componentType, a.normalized);
                }
            }
        }
        for (double v : *out) {
            if (!std::isfinite(v))
                return name_ + ": " + label + " holds a value that is not a finite number";
        }
        return {};
    }

  private:
    const tinygltf::Model& m_;
    std::string name_;
    const LoadLimits& limits_;
};

glm::mat4 local_matrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        float v[16];
        for (int i = 0; i < 16; ++i)
            v[i] = static_cast<float>(n.matrix[static_cast<std::size_t>(i)]);
        return glm::make_mat4(v);
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (n.translation.size() == 3) {
        t = glm::translate(glm::mat4(1.0f),
                           glm::vec3(n.translation[0], n.translation[1], n.translation[2]));
    }
    if (n.rotation.size() == 4) {
        const glm::quat q(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                          static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2]));
        r = glm::mat4_cast(glm::normalize(q));
    }
    if (n.scale.size() == 3)
        s = glm::scale(glm::mat4(1.0f), glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
    return t * r * s;
}

Wrap wrap_of(int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return Wrap::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return Wrap::MirroredRepeat;
        default:
            return Wrap::Repeat;
    }
}

std::string extension_for_mime(const std::string& mime) {
    if (mime == "image/png") return ".png";
    if (mime == "image/jpeg") return ".jpg";
    if (mime == "image/ktx2") return ".ktx2";
    if (mime == "image/webp") return ".webp";
    return ".png";
}

double number_of(const tinygltf::Value& v) {
    return v.IsNumber() ? v.GetNumberAsDouble() : 0.0;
}

}  // namespace

std::string load_gltf(const std::string& path, Model* out, const LoadLimits& limits) {
    const std::string name = file_name(path);
    std::vector<std::uint8_t> bytes;
    std::string err = read_file(path, &bytes, limits.max_file_bytes);
    if (!err.empty()) return err;
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (!binary && lower_extension(path) == ".glb")
        return name + ": not a GLB file (the 'glTF' magic is missing)";
    if (binary && bytes.size() >= 12) {
        std::uint32_t declared;
        std::memcpy(&declared, bytes.data() + 8, 4);
        if (declared > bytes.size())
            return name + ": truncated GLB (it declares " + std::to_string(declared) +
                   " bytes, the file has " + std::to_string(bytes.size()) + ")";
    }

    tinygltf::TinyGLTF loader;
    ImageCapture capture;
    loader.SetImageLoader(capture_image, &capture);
    tinygltf::Model m;
    std::string terr, twarn;
    const std::string base_dir = fs::path(path).parent_path().string();
    const bool ok = binary
                        ? loader.LoadBinaryFromMemory(&m, &terr, &twarn, bytes.data(),
                                                      static_cast<unsigned>(bytes.size()), base_dir)
                        : loader.LoadASCIIFromString(&m, &terr, &twarn,
                                                     reinterpret_cast<const char*>(bytes.data()),
                                                     static_cast<unsigned>(bytes.size()), base_dir);
    if (!ok) return name + ": " + first_line(terr.empty() ? "not a valid glTF file" : terr);
    for (const std::string& ext : m.extensionsRequired) {
        if (ext == "KHR_draco_mesh_compression")
            return name +
                   ": uses Draco mesh compression (KHR_draco_mesh_compression), which texstitch "
                   "does not read; export it uncompressed";
        if (ext == "EXT_meshopt_compression")
            return name +
                   ": uses meshopt compression (EXT_meshopt_compression), which texstitch does not "
                   "read; export it uncompressed";
        if (ext == "KHR_texture_basisu")
            return name +
                   ": uses KTX2/Basis textures (KHR_texture_basisu), which texstitch does not "
                   "read; export PNG or JPEG textures";
    }
    if (!twarn.empty()) out->warnings.push_back(name + ": " + first_line(twarn));

    GltfReader reader(m, name, limits);
    Model model;
    model.path = path;
    Scene& scene = model.scene;

    // Images: names for stitched copies, and where their bytes are.
    std::set<std::string> taken;
    const std::string stem = fs::path(path).stem().string();
    for (std::size_t i = 0; i < m.images.size(); ++i) {
        const tinygltf::Image& img = m.images[i];
        ModelImage mi;
        mi.mime_type = img.mimeType;
        const bool external = !img.uri.empty() && img.uri.rfind("data:", 0) != 0;
        if (external) {
            const std::string decoded = uri_decode(img.uri);
            mi.path = (fs::path(base_dir) / decoded).lexically_normal().string();
            mi.name = fs::path(decoded).filename().string();
        } else {
            std::string ext = extension_for_mime(img.mimeType);
            if (!img.uri.empty()) {
                const std::size_t semi = img.uri.find(';');
                ext =
                    extension_for_mime(img.uri.substr(5, semi == std::string::npos ? 0 : semi - 5));
            }
            mi.name =
                stem + "_" + (img.name.empty() ? "image" + std::to_string(i) : img.name) + ext;
            auto it = capture.bytes.find(static_cast<int>(i));
            if (it != capture.bytes.end()) mi.embedded = std::move(it->second);
            if (img.bufferView >= 0) {
                if (img.bufferView >= static_cast<int>(m.bufferViews.size()))
                    return name + ": image " + std::to_string(i) + " refers to buffer view " +
                           std::to_string(img.bufferView) + ", which does not exist";
                const tinygltf::BufferView& view =
                    m.bufferViews[static_cast<std::size_t>(img.bufferView)];
                if (view.buffer < 0 || view.buffer >= static_cast<int>(m.buffers.size()) ||
                    view.byteOffset >
                        m.buffers[static_cast<std::size_t>(view.buffer)].data.size() ||
                    view.byteLength > m.buffers[static_cast<std::size_t>(view.buffer)].data.size() -
                                          view.byteOffset)
                    return name + ": image " + std::to_string(i) + "'s buffer view " +
                           std::to_string(img.bufferView) + " runs past the end of its buffer";
                const auto& data = m.buffers[static_cast<std::size_t>(view.buffer)].data;
                mi.embedded.assign(
                    data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset),
                    data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset + view.byteLength));
            }
        }
        for (char& c : mi.name) {
            if (c == '/' || c == '\\' || c == ':') c = '_';
        }
        std::string unique = mi.name;
        for (int k = 2; taken.count(unique); ++k) {
            unique = fs::path(mi.name).stem().string() + "_" + std::to_string(k) +
                     fs::path(mi.name).extension().string();
        }
        mi.name = unique;
        taken.insert(unique);
        model.images.push_back(std::move(mi));
    }

    // Materials.
    auto bind = [&](const std::string& mat_name, const char* channel, int tex_index, int tex_coord,
                    const tinygltf::ExtensionMap& exts, TextureBinding* b) -> std::string {
        if (tex_index < 0) return {};
        if (tex_index >= static_cast<int>(m.textures.size())) {
            return name + ": material '" + mat_name + "' " + channel + " refers to texture " +
                   std::to_string(tex_index) + ", which does not exist";
        }
        const tinygltf::Texture& t = m.textures[static_cast<std::size_t>(tex_index)];
        int source = t.source;
        if (source < 0) {
            for (const char* e : {"KHR_texture_basisu", "EXT_texture_webp", "MSFT_texture_dds"}) {
                if (t.extensions.count(e))
                    return name + ": material '" + mat_name + "' " + channel + " uses a " + e +
                           " texture, which texstitch does not support";
            }
            return name + ": material '" + mat_name + "' " + channel + " texture has no image";
        }
        if (source >= static_cast<int>(m.images.size())) {
            return name + ": texture " + std::to_string(tex_index) + " refers to image " +
                   std::to_string(source) + ", which does not exist";
        }
        b->image = source;
        b->uv_set = tex_coord;
        if (t.sampler >= 0 && t.sampler < static_cast<int>(m.samplers.size())) {
            b->wrap_s = wrap_of(m.samplers[static_cast<std::size_t>(t.sampler)].wrapS);
            b->wrap_t = wrap_of(m.samplers[static_cast<std::size_t>(t.sampler)].wrapT);
        }
        auto tt = exts.find("KHR_texture_transform");
        if (tt != exts.end() && tt->second.IsObject()) {
            const tinygltf::Value& v = tt->second;
            glm::vec2 offset(0.0f), scale(1.0f);
            float rotation = 0.0f;
            if (v.Has("offset") && v.Get("offset").ArrayLen() == 2)
                offset = {number_of(v.Get("offset").Get(0)), number_of(v.Get("offset").Get(1))};
            if (v.Has("scale") && v.Get("scale").ArrayLen() == 2)
                scale = {number_of(v.Get("scale").Get(0)), number_of(v.Get("scale").Get(1))};
            if (v.Has("rotation")) rotation = static_cast<float>(number_of(v.Get("rotation")));
            if (v.Has("texCoord") && v.Get("texCoord").IsInt())
                b->uv_set = v.Get("texCoord").GetNumberAsInt();
            const float c = std::cos(rotation), s = std::sin(rotation);
            const glm::mat3 T(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
            const glm::mat3 R(c, -s, 0, s, c, 0, 0, 0, 1);
            const glm::mat3 S(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
            b->uv_transform = T * R * S;
        }
        model.images[static_cast<std::size_t>(source)].used = true;
        return {};
    };
    for (const tinygltf::Material& mat : m.materials) {
        Material out_mat;
        out_mat.name = mat.name;
        if (mat.pbrMetallicRoughness.baseColorFactor.size() == 4) {
            const auto& f = mat.pbrMetallicRoughness.baseColorFactor;
            out_mat.base_color_factor =
                glm::vec4(static_cast<float>(f[0]), static_cast<float>(f[1]),
                          static_cast<float>(f[2]), static_cast<float>(f[3]));
        }
        const auto& pbr = mat.pbrMetallicRoughness;
        std::string e = bind(mat.name, "baseColorTexture", pbr.baseColorTexture.index,
                             pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions,
                             &out_mat.channels[static_cast<int>(Channel::BaseColor)]);
        if (e.empty())
            e = bind(mat.name, "normalTexture", mat.normalTexture.index, mat.normalTexture.texCoord,
                     mat.normalTexture.extensions,
                     &out_mat.channels[static_cast<int>(Channel::Normal)]);
        if (e.empty())
            e = bind(mat.name, "metallicRoughnessTexture", pbr.metallicRoughnessTexture.index,
                     pbr.metallicRoughnessTexture.texCoord, pbr.metallicRoughnessTexture.extensions,
                     &out_mat.channels[static_cast<int>(Channel::MetallicRoughness)]);
        if (e.empty())
            e = bind(mat.name, "occlusionTexture", mat.occlusionTexture.index,
                     mat.occlusionTexture.texCoord, mat.occlusionTexture.extensions,
                     &out_mat.channels[static_cast<int>(Channel::Occlusion)]);
        if (e.empty())
            e = bind(mat.name, "emissiveTexture", mat.emissiveTexture.index,
                     mat.emissiveTexture.texCoord, mat.emissiveTexture.extensions,
                     &out_mat.channels[static_cast<int>(Channel::Emissive)]);
        if (!e.empty()) return e;
        scene.materials.push_back(std::move(out_mat));
    }

    // Node hierarchy: parents, cycle check, world matrices.
    const std::size_t node_count = m.nodes.size();
    std::vector<int> parent(node_count, -1);
    for (std::size_t i = 0; i < node_count; ++i) {
        for (int c : m.nodes[i].children) {
            if (c < 0 || c >= static_cast<int>(node_count))
                return name + ": node " + std::to_string(i) + " has child " + std::to_string(c) +
                       ", which does not exist";
            if (parent[static_cast<std::size_t>(c)] != -1 || c == static_cast<int>(i)) {
                return name + ": node " + std::to_string(c) +
                       " has more than one parent or is its own ancestor (node hierarchy is not a "
                       "tree)";
            }
            parent[static_cast<std::size_t>(c)] = static_cast<int>(i);
        }
    }
    std::vector<glm::mat4> world(node_count, glm::mat4(1.0f));
    std::vector<int> state(node_count, 0);  // 0 new, 1 in progress, 2 done
    std::function<std::string(int)> resolve = [&](int n) -> std::string {
        std::vector<int> chain;
        for (int k = n; k >= 0 && state[static_cast<std::size_t>(k)] != 2;
             k = parent[static_cast<std::size_t>(k)]) {
            if (state[static_cast<std::size_t>(k)] == 1)
                return name + ": the node hierarchy has a cycle through node " + std::to_string(k);
            state[static_cast<std::size_t>(k)] = 1;
            chain.push_back(k);
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const int p = parent[static_cast<std::size_t>(*it)];
            world[static_cast<std::size_t>(*it)] =
                (p >= 0 ? world[static_cast<std::size_t>(p)] : glm::mat4(1.0f)) *
                local_matrix(m.nodes[static_cast<std::size_t>(*it)]);
            state[static_cast<std::size_t>(*it)] = 2;
        }
        return {};
    };
    for (std::size_t i = 0; i < node_count; ++i) {
        std::string e = resolve(static_cast<int>(i));
        if (!e.empty()) return e;
    }

    // The nodes of the default scene (scene 0, or every root when there are no scenes).
    std::vector<int> roots;
    if (!m.scenes.empty()) {
        const int si = (m.defaultScene >= 0 && m.defaultScene < static_cast<int>(m.scenes.size()))
                           ? m.defaultScene
                           : 0;
        roots = m.scenes[static_cast<std::size_t>(si)].nodes;
    } else {
        for (std::size_t i = 0; i < node_count; ++i) {
            if (parent[i] < 0) roots.push_back(static_cast<int>(i));
        }
    }
    std::vector<int> order;
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        if (n < 0 || n >= static_cast<int>(node_count))
            return name + ": the scene refers to node " + std::to_string(n) +
                   ", which does not exist";
        order.push_back(n);
        const auto& ch = m.nodes[static_cast<std::size_t>(n)].children;
        stack.insert(stack.end(), ch.rbegin(), ch.rend());
    }

    std::uint64_t triangles = 0;
    bool any_uv = false;
    for (int ni : order) {
        const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(ni)];
        if (node.mesh < 0) continue;
        if (node.mesh >= static_cast<int>(m.meshes.size()))
            return name + ": node " + std::to_string(ni) + " refers to mesh " +
                   std::to_string(node.mesh) + ", which does not exist";
        const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(node.mesh)];
        const std::string mesh_label =
            "mesh '" + (mesh.name.empty() ? std::to_string(node.mesh) : mesh.name) + "'";
        // Skin: joint matrices in the rest pose.
        std::vector<glm::mat4> joints;
        if (node.skin >= 0) {
            if (node.skin >= static_cast<int>(m.skins.size()))
                return name + ": node " + std::to_string(ni) + " refers to skin " +
                       std::to_string(node.skin) + ", which does not exist";
            const tinygltf::Skin& skin = m.skins[static_cast<std::size_t>(node.skin)];
            std::vector<double> ibm;
            if (skin.inverseBindMatrices >= 0) {
                err =
                    reader.read(skin.inverseBindMatrices, 16,
                                "skin " + std::to_string(node.skin) + " inverseBindMatrices", &ibm);
                if (!err.empty()) return err;
                if (ibm.size() < skin.joints.size() * 16)
                    return name + ": skin " + std::to_string(node.skin) +
                           " has fewer inverse bind matrices than joints";
            }
            for (std::size_t j = 0; j < skin.joints.size(); ++j) {
                const int jn = skin.joints[j];
                if (jn < 0 || jn >= static_cast<int>(node_count))
                    return name + ": skin " + std::to_string(node.skin) + " refers to node " +
                           std::to_string(jn) + ", which does not exist";
                glm::mat4 inv(1.0f);
                if (!ibm.empty()) {
                    float v[16];
                    for (int k = 0; k < 16; ++k)
                        v[k] = static_cast<float>(ibm[j * 16 + static_cast<std::size_t>(k)]);
                    inv = glm::make_mat4(v);
                }
                joints.push_back(world[static_cast<std::size_t>(jn)] * inv);
            }
        }
        const glm::mat4 node_world = world[static_cast<std::size_t>(ni)];
        for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            const tinygltf::Primitive& prim = mesh.primitives[pi];
            const std::string label = mesh_label + " primitive " + std::to_string(pi);
            const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
            if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                mode != TINYGLTF_MODE_TRIANGLE_FAN) {
                return name + ": " + label +
                       " is made of points or lines, not triangles; texstitch stitches only "
                       "triangle meshes";
            }
            auto pos_it = prim.attributes.find("POSITION");
            if (pos_it == prim.attributes.end())
                return name + ": " + label + " has no POSITION attribute";
            std::vector<double> pos, nrm, idx, jnt, wgt;
            err = reader.read(pos_it->second, 3, label + " POSITION", &pos);
            if (!err.empty()) return err;
            const std::size_t vcount = pos.size() / 3;
            auto nrm_it = prim.attributes.find("NORMAL");
            if (nrm_it != prim.attributes.end()) {
                err = reader.read(nrm_it->second, 3, label + " NORMAL", &nrm);
                if (!err.empty()) return err;
                if (nrm.size() != pos.size()) nrm.clear();
            }
            std::vector<double> tan;
            auto tan_it = prim.attributes.find("TANGENT");
            if (tan_it != prim.attributes.end()) {
                err = reader.read(tan_it->second, 4, label + " TANGENT", &tan);
                if (!err.empty()) return err;
                if (tan.size() != vcount * 4) tan.clear();
            }
            Primitive out_prim;
            out_prim.name = label;
            out_prim.material = prim.material;
            if (prim.material >= static_cast<int>(scene.materials.size()))
                return name + ": " + label + " refers to material " +
                       std::to_string(prim.material) + ", which does not exist";
            for (int set = 0;; ++set) {
                auto it = prim.attributes.find("TEXCOORD_" + std::to_string(set));
                if (it == prim.attributes.end()) break;
                std::vector<double> uv;
                err = reader.read(it->second, 2, label + " TEXCOORD_" + std::to_string(set), &uv);
                if (!err.empty()) return err;
                if (uv.size() / 2 != vcount)
                    return name + ": " + label + " TEXCOORD_" + std::to_string(set) +
                           " has a different vertex count than POSITION";
                std::vector<glm::vec2> v(vcount);
                for (std::size_t k = 0; k < vcount; ++k)
                    v[k] = {static_cast<float>(uv[k * 2]), static_cast<float>(uv[k * 2 + 1])};
                out_prim.uv_sets.push_back(std::move(v));
                any_uv = true;
            }
            if (prim.material >= 0) {
                const Material& mat = scene.materials[static_cast<std::size_t>(prim.material)];
                for (int c = 0; c < kChannelCount; ++c) {
                    const TextureBinding& b = mat.channels[static_cast<std::size_t>(c)];
                    if (b.image >= 0 && b.uv_set >= static_cast<int>(out_prim.uv_sets.size())) {
                        return name + ": " + label + " has no TEXCOORD_" +
                               std::to_string(b.uv_set) + ", which material '" + mat.name +
                               "' samples for " + channel_name(static_cast<Channel>(c));
                    }
                }
            }
            // Skinning weights.
            bool skinned = !joints.empty() && prim.attributes.count("JOINTS_0") &&
                           prim.attributes.count("WEIGHTS_0");
            if (skinned) {
                err = reader.read(prim.attributes.at("JOINTS_0"), 4, label + " JOINTS_0", &jnt);
                if (err.empty())
                    err =
                        reader.read(prim.attributes.at("WEIGHTS_0"), 4, label + " WEIGHTS_0", &wgt);
                if (!err.empty()) return err;
                if (jnt.size() != vcount * 4 || wgt.size() != vcount * 4) skinned = false;
            }
            out_prim.positions.resize(vcount);
            if (!nrm.empty()) out_prim.normals.resize(vcount);
            std::vector<glm::vec4> vertex_tangents(tan.empty() ? 0 : vcount);
            for (std::size_t k = 0; k < vcount; ++k) {
                glm::mat4 xf = node_world;
                if (skinned) {
                    glm::mat4 sum(0.0f);
                    double total = 0.0;
                    for (int c = 0; c < 4; ++c) {
                        const double w = wgt[k * 4 + static_cast<std::size_t>(c)];
                        const auto j =
                            static_cast<std::size_t>(jnt[k * 4 + static_cast<std::size_t>(c)]);
                        if (w == 0.0) continue;
                        if (j >= joints.size())
                            return name + ": " + label + " JOINTS_0 names joint " +
                                   std::to_string(j) + ", but the skin has " +
                                   std::to_string(joints.size());
                        sum += joints[j] * static_cast<float>(w);
                        total += w;
                    }
                    if (total > 0.0) xf = sum * static_cast<float>(1.0 / total);
                }
                const glm::vec3 p(static_cast<float>(pos[k * 3]),
                                  static_cast<float>(pos[k * 3 + 1]),
                                  static_cast<float>(pos[k * 3 + 2]));
                out_prim.positions[k] = glm::vec3(xf * glm::vec4(p, 1.0f));
                if (!nrm.empty()) {
                    const glm::vec3 n(static_cast<float>(nrm[k * 3]),
                                      static_cast<float>(nrm[k * 3 + 1]),
                                      static_cast<float>(nrm[k * 3 + 2]));
                    const glm::vec3 wn = glm::transpose(glm::inverse(glm::mat3(xf))) * n;
                    const float len = glm::length(wn);
                    out_prim.normals[k] = len > 0.0f ? wn / len : glm::vec3(0.0f, 0.0f, 1.0f);
                }
                if (!tan.empty()) {
                    // A tangent is a direction on the surface: it turns with the transform, and
                    // a mirroring transform flips its handedness.
                    const glm::mat3 linear(xf);
                    const glm::vec3 t = linear * glm::vec3(static_cast<float>(tan[k * 4]),
                                                           static_cast<float>(tan[k * 4 + 1]),
                                                           static_cast<float>(tan[k * 4 + 2]));
                    const float len = glm::length(t);
                    const float w = tan[k * 4 + 3] < 0.0 ? -1.0f : 1.0f;
                    vertex_tangents[k] =
                        glm::vec4(len > 0.0f ? t / len : glm::vec3(1.0f, 0.0f, 0.0f),
                                  glm::determinant(linear) < 0.0f ? -w : w);
                }
            }
            // Indices, as a triangle list.
            std::vector<std::uint32_t> raw;
            if (prim.indices >= 0) {
                err = reader.read(prim.indices, 1, label + " indices", &idx);
                if (!err.empty()) return err;
                raw.reserve(idx.size());
                for (double v : idx) {
                    if (v < 0 || v >= static_cast<double>(vcount)) {
                        return name + ": " + label + " has index " +
                               std::to_string(static_cast<long long>(v)) +
                               ", out of range for its " + std::to_string(vcount) + " vertices";
                    }
                    raw.push_back(static_cast<std::uint32_t>(v));
                }
            } else {
                raw.resize(vcount);
                for (std::size_t k = 0; k < vcount; ++k) raw[k] = static_cast<std::uint32_t>(k);
            }
            triangles_from(mode, raw, &out_prim.indices);
            // A mirroring transform turns the winding around; keep geometric normals outward.
            const bool mirrored = !skinned && glm::determinant(glm::mat3(node_world)) < 0.0f;
            if (mirrored) {
                for (std::size_t t = 0; t + 2 < out_prim.indices.size(); t += 3)
                    std::swap(out_prim.indices[t + 1], out_prim.indices[t + 2]);
            }
            if (!vertex_tangents.empty()) {
                out_prim.corner_tangents.reserve(out_prim.indices.size());
                for (std::uint32_t v : out_prim.indices)
                    out_prim.corner_tangents.push_back(vertex_tangents[v]);
            }
            triangles += out_prim.indices.size() / 3;
            if (triangles > limits.max_triangles)
                return name + ": more than " + std::to_string(limits.max_triangles) + " triangles";
            scene.primitives.push_back(std::move(out_prim));
        }
    }
    if (scene.primitives.empty()) return name + ": the scene has no triangle meshes";
    if (!any_uv)
        return name + ": no mesh has texture coordinates, so there is no texture to stitch into";

    err = finish_images(name, &model, limits);
    if (!err.empty()) return err;
    model.warnings.insert(model.warnings.begin(), out->warnings.begin(), out->warnings.end());
    *out = std::move(model);
    return {};
}

}  // namespace texstitch::io
