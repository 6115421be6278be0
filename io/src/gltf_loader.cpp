// glTF 2.0 (.gltf and .glb) into a Scene: the default scene in its rest pose, every accessor read
// bounds-checked, images captured undecoded so that OpenImageIO reads them later.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include <glm/gtc/type_ptr.hpp>

#include "loader_common.h"
#include "texstitch/io/text.h"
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
    // its buffer; those bytes are copied after the load, bounds-checked (read_image_view).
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

// The glTF file being read: tinygltf's model, the file's name for errors, and bounds-checked
// accessor reads. Holds references to the model and the limits, which must outlive it.
class GltfReader {
  public:
    GltfReader(const tinygltf::Model& m, std::string name, const LoadLimits& limits)
        : m_(m), name_(std::move(name)), limits_(limits) {}

    const tinygltf::Model& model() const { return m_; }
    const std::string& name() const { return name_; }
    // "NAME: what", the one-line error of every step.
    std::string fail(const std::string& what) const { return name_ + ": " + what; }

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

// One glTF file as tinygltf parsed it, with the image bytes tinygltf handed over undecoded.
struct ParsedGltf {
    tinygltf::Model m;
    ImageCapture capture;  // filled while parsing: the loader keeps a pointer to it
    std::string base_dir;  // the file's folder, which relative uris resolve against
};

// Reads the file at `path` (at most limits.max_file_bytes) and parses it with tinygltf, as a GLB
// when it starts with the 'glTF' magic and as glTF JSON otherwise. Refuses a .glb without the
// magic, a GLB shorter than its header declares, and a file that requires Draco, meshopt or
// Basis, naming the extension. Appends tinygltf's warning, if any, to *warnings. Returns "" or a
// one-line error naming the file.
std::string parse_gltf(const std::string& path, const LoadLimits& limits, ParsedGltf* out,
                       std::vector<std::string>* warnings) {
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
    loader.SetImageLoader(capture_image, &out->capture);
    std::string terr, twarn;
    out->base_dir = fs::path(path).parent_path().string();
    const bool ok =
        binary ? loader.LoadBinaryFromMemory(&out->m, &terr, &twarn, bytes.data(),
                                             static_cast<unsigned>(bytes.size()), out->base_dir)
               : loader.LoadASCIIFromString(&out->m, &terr, &twarn,
                                            reinterpret_cast<const char*>(bytes.data()),
                                            static_cast<unsigned>(bytes.size()), out->base_dir);
    if (!ok) {
        // A JSON syntax error in plain words, never nlohmann's message with the file's bytes.
        std::string syntax;
        if (!binary) {
            syntax = json_syntax_error(reinterpret_cast<const char*>(bytes.data()), bytes.size(), 0,
                                       "glTF JSON");
        } else if (bytes.size() >= 20) {
            std::uint32_t length;
            std::memcpy(&length, bytes.data() + 12, 4);
            const std::size_t n = std::min<std::size_t>(length, bytes.size() - 20);
            syntax = json_syntax_error(reinterpret_cast<const char*>(bytes.data()) + 20, n, 20,
                                       "glTF JSON");
        }
        if (!syntax.empty()) return name + ": " + syntax;
        std::string reason = first_line(terr.empty() ? "not a valid glTF file" : terr);
        // Any other message of nlohmann's inside tinygltf's, without its tag.
        const std::size_t tag = reason.find("[json.exception.");
        if (tag != std::string::npos) {
            const std::size_t end = reason.find("] ", tag);
            reason.erase(tag, end == std::string::npos ? std::string::npos : end + 2 - tag);
        }
        return name + ": " + printable(reason);
    }
    for (const std::string& ext : out->m.extensionsRequired) {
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
    if (!twarn.empty()) warnings->push_back(name + ": " + first_line(twarn));
    return {};
}

// The encoded bytes of image `index`, which lives in buffer view `view`, checked to lie inside
// its buffer. Returns "" or an error naming the image.
std::string read_image_view(const GltfReader& gltf, std::size_t index, int view,
                            std::vector<std::uint8_t>* out) {
    const tinygltf::Model& m = gltf.model();
    if (view >= static_cast<int>(m.bufferViews.size()))
        return gltf.fail("image " + std::to_string(index) + " refers to buffer view " +
                         std::to_string(view) + ", which does not exist");
    const tinygltf::BufferView& bv = m.bufferViews[static_cast<std::size_t>(view)];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m.buffers.size()) ||
        bv.byteOffset > m.buffers[static_cast<std::size_t>(bv.buffer)].data.size() ||
        bv.byteLength > m.buffers[static_cast<std::size_t>(bv.buffer)].data.size() - bv.byteOffset)
        return gltf.fail("image " + std::to_string(index) + "'s buffer view " +
                         std::to_string(view) + " runs past the end of its buffer");
    const auto& data = m.buffers[static_cast<std::size_t>(bv.buffer)].data;
    out->assign(data.begin() + static_cast<std::ptrdiff_t>(bv.byteOffset),
                data.begin() + static_cast<std::ptrdiff_t>(bv.byteOffset + bv.byteLength));
    return {};
}

// One ModelImage per glTF image, in the file's order, none yet marked used. An external image
// gets its path (the uri percent-decoded, against base_dir) and its file name; an embedded one
// (a data: uri, or a buffer view: tinygltf does not check the view, so it is checked here) its
// encoded bytes and the name MODELSTEM_NAME.EXT (MODELSTEM_imageN.EXT without a name), EXT from
// its mime type. Every name is made a plain file name ('/', '\', ':' become '_') and unique
// ("_2", "_3", ... before the extension). The bytes tinygltf captured are moved out of
// *captured. Returns "" or an error naming the image.
std::string read_images(const GltfReader& gltf, const std::string& path,
                        const std::string& base_dir,
                        std::map<int, std::vector<std::uint8_t>>* captured,
                        std::vector<ModelImage>* images) {
    const tinygltf::Model& m = gltf.model();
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
            auto it = captured->find(static_cast<int>(i));
            if (it != captured->end()) mi.embedded = std::move(it->second);
            if (img.bufferView >= 0) {
                std::string err = read_image_view(gltf, i, img.bufferView, &mi.embedded);
                if (!err.empty()) return err;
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
        images->push_back(std::move(mi));
    }
    return {};
}

// A KHR_texture_transform object (`v`) into b->uv_transform (uv' = T * R * S * uv, the
// extension's order) and, when it names one, b->uv_set. Missing fields keep their defaults.
void read_texture_transform(const tinygltf::Value& v, TextureBinding* b) {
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

// A material's reference to a texture (glTF's textureInfo), by the field that holds it.
struct TextureRef {
    const char* field;  // "baseColorTexture", ... for errors
    Channel channel;
    int index;      // into the file's textures; < 0: none
    int tex_coord;  // TEXCOORD_n
    const tinygltf::ExtensionMap* extensions;
};

// Binds `ref` of material `mat_name` into *b: its image, uv set, the sampler's wrap modes and
// KHR_texture_transform, and marks the image used in *images. A ref without a texture binds
// nothing. Returns "" or an error for a texture or image that does not exist, or a texture
// whose image texstitch cannot read (Basis, WebP, DDS).
std::string bind_texture(const GltfReader& gltf, const std::string& mat_name, const TextureRef& ref,
                         std::vector<ModelImage>* images, TextureBinding* b) {
    const tinygltf::Model& m = gltf.model();
    if (ref.index < 0) return {};
    if (ref.index >= static_cast<int>(m.textures.size())) {
        return gltf.fail("material '" + mat_name + "' " + ref.field + " refers to texture " +
                         std::to_string(ref.index) + ", which does not exist");
    }
    const tinygltf::Texture& t = m.textures[static_cast<std::size_t>(ref.index)];
    const int source = t.source;
    if (source < 0) {
        for (const char* e : {"KHR_texture_basisu", "EXT_texture_webp", "MSFT_texture_dds"}) {
            if (t.extensions.count(e))
                return gltf.fail("material '" + mat_name + "' " + ref.field + " uses a " + e +
                                 " texture, which texstitch does not support");
        }
        return gltf.fail("material '" + mat_name + "' " + ref.field + " texture has no image");
    }
    if (source >= static_cast<int>(m.images.size())) {
        return gltf.fail("texture " + std::to_string(ref.index) + " refers to image " +
                         std::to_string(source) + ", which does not exist");
    }
    b->image = source;
    b->uv_set = ref.tex_coord;
    if (t.sampler >= 0 && t.sampler < static_cast<int>(m.samplers.size())) {
        b->wrap_s = wrap_of(m.samplers[static_cast<std::size_t>(t.sampler)].wrapS);
        b->wrap_t = wrap_of(m.samplers[static_cast<std::size_t>(t.sampler)].wrapT);
    }
    auto tt = ref.extensions->find("KHR_texture_transform");
    if (tt != ref.extensions->end() && tt->second.IsObject()) read_texture_transform(tt->second, b);
    (*images)[static_cast<std::size_t>(source)].used = true;
    return {};
}

// One Material per glTF material, in the file's order: its name, base colour factor and the
// textures of its five channels (bind_texture), marking each bound image used in *images.
// Returns "" or the first binding's error.
std::string read_materials(const GltfReader& gltf, std::vector<ModelImage>* images,
                           std::vector<Material>* materials) {
    for (const tinygltf::Material& mat : gltf.model().materials) {
        Material out;
        out.name = mat.name;
        const auto& pbr = mat.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4) {
            const auto& f = pbr.baseColorFactor;
            out.base_color_factor = glm::vec4(static_cast<float>(f[0]), static_cast<float>(f[1]),
                                              static_cast<float>(f[2]), static_cast<float>(f[3]));
        }
        const TextureRef refs[] = {
            {"baseColorTexture", Channel::BaseColor, pbr.baseColorTexture.index,
             pbr.baseColorTexture.texCoord, &pbr.baseColorTexture.extensions},
            {"normalTexture", Channel::Normal, mat.normalTexture.index, mat.normalTexture.texCoord,
             &mat.normalTexture.extensions},
            {"metallicRoughnessTexture", Channel::MetallicRoughness,
             pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
             &pbr.metallicRoughnessTexture.extensions},
            {"occlusionTexture", Channel::Occlusion, mat.occlusionTexture.index,
             mat.occlusionTexture.texCoord, &mat.occlusionTexture.extensions},
            {"emissiveTexture", Channel::Emissive, mat.emissiveTexture.index,
             mat.emissiveTexture.texCoord, &mat.emissiveTexture.extensions},
        };
        for (const TextureRef& ref : refs) {
            std::string err = bind_texture(gltf, mat.name, ref, images,
                                           &out.channels[static_cast<int>(ref.channel)]);
            if (!err.empty()) return err;
        }
        materials->push_back(std::move(out));
    }
    return {};
}

// Each node's parent (-1 for a root), from the nodes' children lists. Returns "" or an error for
// a child that does not exist, a node with two parents, or a node that is its own child.
std::string read_node_parents(const GltfReader& gltf, std::vector<int>* parent) {
    const std::vector<tinygltf::Node>& nodes = gltf.model().nodes;
    parent->assign(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        for (int c : nodes[i].children) {
            if (c < 0 || c >= static_cast<int>(nodes.size()))
                return gltf.fail("node " + std::to_string(i) + " has child " + std::to_string(c) +
                                 ", which does not exist");
            if ((*parent)[static_cast<std::size_t>(c)] != -1 || c == static_cast<int>(i)) {
                return gltf.fail("node " + std::to_string(c) +
                                 " has more than one parent or is its own ancestor (node hierarchy "
                                 "is not a tree)");
            }
            (*parent)[static_cast<std::size_t>(c)] = static_cast<int>(i);
        }
    }
    return {};
}

// Each node's world matrix (scene space from node space: its ancestors' local matrices, root
// first, times its own), for every node of the file, given read_node_parents' `parent`. Returns
// "" or an error naming a node on a cycle.
std::string read_node_matrices(const GltfReader& gltf, const std::vector<int>& parent,
                               std::vector<glm::mat4>* world) {
    const std::vector<tinygltf::Node>& nodes = gltf.model().nodes;
    world->assign(nodes.size(), glm::mat4(1.0f));
    enum class State { New, InProgress, Done };
    std::vector<State> state(nodes.size(), State::New);
    std::vector<int> chain;  // a node and its ancestors up to the first one done, child first
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        chain.clear();
        for (int k = static_cast<int>(n);
             k >= 0 && state[static_cast<std::size_t>(k)] != State::Done;
             k = parent[static_cast<std::size_t>(k)]) {
            if (state[static_cast<std::size_t>(k)] == State::InProgress)
                return gltf.fail("the node hierarchy has a cycle through node " +
                                 std::to_string(k));
            state[static_cast<std::size_t>(k)] = State::InProgress;
            chain.push_back(k);
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const int p = parent[static_cast<std::size_t>(*it)];
            (*world)[static_cast<std::size_t>(*it)] =
                (p >= 0 ? (*world)[static_cast<std::size_t>(p)] : glm::mat4(1.0f)) *
                local_matrix(nodes[static_cast<std::size_t>(*it)]);
            state[static_cast<std::size_t>(*it)] = State::Done;
        }
    }
    return {};
}

// The nodes of the default scene (the file's `scene`, else scene 0; with no scenes, every root),
// depth first, each before its children, children in their listed order. Returns "" or an error
// for a scene node that does not exist.
std::string read_scene_nodes(const GltfReader& gltf, const std::vector<int>& parent,
                             std::vector<int>* order) {
    const tinygltf::Model& m = gltf.model();
    const std::size_t node_count = m.nodes.size();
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
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        if (n < 0 || n >= static_cast<int>(node_count))
            return gltf.fail("the scene refers to node " + std::to_string(n) +
                             ", which does not exist");
        order->push_back(n);
        const auto& ch = m.nodes[static_cast<std::size_t>(n)].children;
        stack.insert(stack.end(), ch.rbegin(), ch.rend());
    }
    return {};
}

// The rest pose of node `ni`'s skin, if it has one: per joint, scene space from bind space
// (the joint's world matrix times its inverse bind matrix, identity when the skin has none).
// *joints stays empty for a node without a skin. Returns "" or an error for a skin, joint node
// or inverse bind accessor that does not exist or is too short.
std::string read_skin_rest_pose(const GltfReader& gltf, int ni, const std::vector<glm::mat4>& world,
                                std::vector<glm::mat4>* joints) {
    const tinygltf::Model& m = gltf.model();
    const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(ni)];
    if (node.skin < 0) return {};
    if (node.skin >= static_cast<int>(m.skins.size()))
        return gltf.fail("node " + std::to_string(ni) + " refers to skin " +
                         std::to_string(node.skin) + ", which does not exist");
    const tinygltf::Skin& skin = m.skins[static_cast<std::size_t>(node.skin)];
    std::vector<double> ibm;
    if (skin.inverseBindMatrices >= 0) {
        std::string err =
            gltf.read(skin.inverseBindMatrices, 16,
                      "skin " + std::to_string(node.skin) + " inverseBindMatrices", &ibm);
        if (!err.empty()) return err;
        if (ibm.size() < skin.joints.size() * 16)
            return gltf.fail("skin " + std::to_string(node.skin) +
                             " has fewer inverse bind matrices than joints");
    }
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        const int jn = skin.joints[j];
        if (jn < 0 || jn >= static_cast<int>(m.nodes.size()))
            return gltf.fail("skin " + std::to_string(node.skin) + " refers to node " +
                             std::to_string(jn) + ", which does not exist");
        glm::mat4 inv(1.0f);
        if (!ibm.empty()) {
            float v[16];
            for (int k = 0; k < 16; ++k)
                v[k] = static_cast<float>(ibm[j * 16 + static_cast<std::size_t>(k)]);
            inv = glm::make_mat4(v);
        }
        joints->push_back(world[static_cast<std::size_t>(jn)] * inv);
    }
    return {};
}

// A primitive's per-vertex attributes as the file stores them (node space), three or four
// doubles a vertex.
struct VertexAttributes {
    std::vector<double> pos;  // POSITION, 3 a vertex
    std::vector<double> nrm;  // NORMAL, 3 a vertex; empty when absent or of another count
    std::vector<double> tan;  // TANGENT xyzw, 4 a vertex; empty when absent or of another count
    std::vector<double> jnt, wgt;  // JOINTS_0 and WEIGHTS_0, 4 a vertex; empty unless skinned
    bool skinned = false;
    std::size_t count() const { return pos.size() / 3; }
};

// POSITION (required), NORMAL and TANGENT of `prim` into *out. Returns "" or an error naming the
// primitive (`label`) and the attribute.
std::string read_vertex_attributes(const GltfReader& gltf, const tinygltf::Primitive& prim,
                                   const std::string& label, VertexAttributes* out) {
    auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) return gltf.fail(label + " has no POSITION attribute");
    std::string err = gltf.read(pos_it->second, 3, label + " POSITION", &out->pos);
    if (!err.empty()) return err;
    auto nrm_it = prim.attributes.find("NORMAL");
    if (nrm_it != prim.attributes.end()) {
        err = gltf.read(nrm_it->second, 3, label + " NORMAL", &out->nrm);
        if (!err.empty()) return err;
        if (out->nrm.size() != out->pos.size()) out->nrm.clear();
    }
    auto tan_it = prim.attributes.find("TANGENT");
    if (tan_it != prim.attributes.end()) {
        err = gltf.read(tan_it->second, 4, label + " TANGENT", &out->tan);
        if (!err.empty()) return err;
        if (out->tan.size() != out->count() * 4) out->tan.clear();
    }
    return {};
}

// TEXCOORD_0, TEXCOORD_1, ... of `prim` (up to the first one missing) into *uv_sets, in texture
// space as the file has it. Returns "" or an error for a set whose vertex count is not
// `vertex_count`.
std::string read_uv_sets(const GltfReader& gltf, const tinygltf::Primitive& prim,
                         const std::string& label, std::size_t vertex_count,
                         std::vector<std::vector<glm::vec2>>* uv_sets) {
    for (int set = 0;; ++set) {
        auto it = prim.attributes.find("TEXCOORD_" + std::to_string(set));
        if (it == prim.attributes.end()) break;
        std::vector<double> uv;
        std::string err = gltf.read(it->second, 2, label + " TEXCOORD_" + std::to_string(set), &uv);
        if (!err.empty()) return err;
        if (uv.size() / 2 != vertex_count)
            return gltf.fail(label + " TEXCOORD_" + std::to_string(set) +
                             " has a different vertex count than POSITION");
        std::vector<glm::vec2> v(vertex_count);
        for (std::size_t k = 0; k < vertex_count; ++k)
            v[k] = {static_cast<float>(uv[k * 2]), static_cast<float>(uv[k * 2 + 1])};
        uv_sets->push_back(std::move(v));
    }
    return {};
}

// Checks that the primitive has every uv set its material's textures sample. Returns "" or an
// error naming the set, the material and the channel.
std::string check_material_uv_sets(const GltfReader& gltf, const std::string& label,
                                   const Material& mat, std::size_t uv_set_count) {
    for (int c = 0; c < kChannelCount; ++c) {
        const TextureBinding& b = mat.channels[static_cast<std::size_t>(c)];
        if (b.image >= 0 && b.uv_set >= static_cast<int>(uv_set_count)) {
            return gltf.fail(label + " has no TEXCOORD_" + std::to_string(b.uv_set) +
                             ", which material '" + mat.name + "' samples for " +
                             channel_name(static_cast<Channel>(c)));
        }
    }
    return {};
}

// JOINTS_0 and WEIGHTS_0 into *attrs when the node has a skin (`has_joints`) and the primitive
// both attributes, one set a vertex; attrs->skinned says whether they were. Returns "" or an
// accessor's error.
std::string read_skin_weights(const GltfReader& gltf, const tinygltf::Primitive& prim,
                              const std::string& label, bool has_joints, VertexAttributes* attrs) {
    attrs->skinned =
        has_joints && prim.attributes.count("JOINTS_0") && prim.attributes.count("WEIGHTS_0");
    if (!attrs->skinned) return {};
    std::string err =
        gltf.read(prim.attributes.at("JOINTS_0"), 4, label + " JOINTS_0", &attrs->jnt);
    if (err.empty())
        err = gltf.read(prim.attributes.at("WEIGHTS_0"), 4, label + " WEIGHTS_0", &attrs->wgt);
    if (!err.empty()) return err;
    if (attrs->jnt.size() != attrs->count() * 4 || attrs->wgt.size() != attrs->count() * 4)
        attrs->skinned = false;
    return {};
}

// Scene space from node space for vertex k of a skinned primitive: its joints' rest-pose matrices
// blended by its weights (normalised to sum 1), or `node_world` when all its weights are 0.
// Returns "" or an error for a joint the skin does not have.
std::string skinned_matrix(const GltfReader& gltf, const std::string& label,
                           const VertexAttributes& attrs, std::size_t k,
                           const std::vector<glm::mat4>& joints, const glm::mat4& node_world,
                           glm::mat4* xf) {
    glm::mat4 sum(0.0f);
    double total = 0.0;
    for (int c = 0; c < 4; ++c) {
        const double w = attrs.wgt[k * 4 + static_cast<std::size_t>(c)];
        const auto j = static_cast<std::size_t>(attrs.jnt[k * 4 + static_cast<std::size_t>(c)]);
        if (w == 0.0) continue;
        if (j >= joints.size())
            return gltf.fail(label + " JOINTS_0 names joint " + std::to_string(j) +
                             ", but the skin has " + std::to_string(joints.size()));
        sum += joints[j] * static_cast<float>(w);
        total += w;
    }
    *xf = total > 0.0 ? sum * static_cast<float>(1.0 / total) : node_world;
    return {};
}

// Every vertex of `attrs` into scene space: out->positions, out->normals (unit length; +Z for a
// degenerate one; empty without NORMAL) and, with TANGENT, *vertex_tangents (unit xyz turned with
// the transform, w the handedness, flipped by a mirroring transform). Skinned primitives are posed
// by their joints (skinned_matrix), others by `node_world`. Returns "" or skinned_matrix's error.
std::string pose_vertices(const GltfReader& gltf, const std::string& label,
                          const VertexAttributes& attrs, const glm::mat4& node_world,
                          const std::vector<glm::mat4>& joints, Primitive* out,
                          std::vector<glm::vec4>* vertex_tangents) {
    const std::size_t vcount = attrs.count();
    const std::vector<double>&pos = attrs.pos, &nrm = attrs.nrm, &tan = attrs.tan;
    out->positions.resize(vcount);
    if (!nrm.empty()) out->normals.resize(vcount);
    vertex_tangents->assign(tan.empty() ? 0 : vcount, glm::vec4(0.0f));
    for (std::size_t k = 0; k < vcount; ++k) {
        glm::mat4 xf = node_world;
        if (attrs.skinned) {
            std::string err = skinned_matrix(gltf, label, attrs, k, joints, node_world, &xf);
            if (!err.empty()) return err;
        }
        const glm::vec3 p(static_cast<float>(pos[k * 3]), static_cast<float>(pos[k * 3 + 1]),
                          static_cast<float>(pos[k * 3 + 2]));
        out->positions[k] = glm::vec3(xf * glm::vec4(p, 1.0f));
        if (!nrm.empty()) {
            const glm::vec3 n(static_cast<float>(nrm[k * 3]), static_cast<float>(nrm[k * 3 + 1]),
                              static_cast<float>(nrm[k * 3 + 2]));
            const glm::vec3 wn = glm::transpose(glm::inverse(glm::mat3(xf))) * n;
            const float len = glm::length(wn);
            out->normals[k] = len > 0.0f ? wn / len : glm::vec3(0.0f, 0.0f, 1.0f);
        }
        if (!tan.empty()) {
            // A tangent is a direction on the surface: it turns with the transform, and a
            // mirroring transform flips its handedness.
            const glm::mat3 linear(xf);
            const glm::vec3 t = linear * glm::vec3(static_cast<float>(tan[k * 4]),
                                                   static_cast<float>(tan[k * 4 + 1]),
                                                   static_cast<float>(tan[k * 4 + 2]));
            const float len = glm::length(t);
            const float w = tan[k * 4 + 3] < 0.0 ? -1.0f : 1.0f;
            (*vertex_tangents)[k] = glm::vec4(len > 0.0f ? t / len : glm::vec3(1.0f, 0.0f, 0.0f),
                                              glm::determinant(linear) < 0.0f ? -w : w);
        }
    }
    return {};
}

// The primitive's indices (or 0, 1, 2, ... without an index accessor) as a triangle list, strips
// and fans unrolled (triangles_from). Returns "" or an error for an index outside
// [0, vertex_count).
std::string read_triangle_indices(const GltfReader& gltf, const tinygltf::Primitive& prim,
                                  const std::string& label, int mode, std::size_t vertex_count,
                                  std::vector<std::uint32_t>* indices) {
    std::vector<std::uint32_t> raw;
    if (prim.indices >= 0) {
        std::vector<double> idx;
        std::string err = gltf.read(prim.indices, 1, label + " indices", &idx);
        if (!err.empty()) return err;
        raw.reserve(idx.size());
        for (double v : idx) {
            if (v < 0 || v >= static_cast<double>(vertex_count)) {
                return gltf.fail(label + " has index " + std::to_string(static_cast<long long>(v)) +
                                 ", out of range for its " + std::to_string(vertex_count) +
                                 " vertices");
            }
            raw.push_back(static_cast<std::uint32_t>(v));
        }
    } else {
        raw.resize(vertex_count);
        for (std::size_t k = 0; k < vertex_count; ++k) raw[k] = static_cast<std::uint32_t>(k);
    }
    triangles_from(mode, raw, indices);
    return {};
}

// One glTF primitive (`label` names it: "mesh 'Body' primitive 2") as a Primitive in scene space:
// triangles only, posed by `node_world` or, when it is skinned, by the rest pose `joints`
// (empty for a node without a skin); winding kept outward under a mirroring node transform; file
// tangents per corner. `materials` are the file's, read before. Returns "" or a one-line error
// naming the file, the primitive and the attribute.
std::string read_primitive(const GltfReader& gltf, const tinygltf::Primitive& prim,
                           const std::string& label, const std::vector<Material>& materials,
                           const glm::mat4& node_world, const std::vector<glm::mat4>& joints,
                           Primitive* out) {
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        return gltf.fail(label +
                         " is made of points or lines, not triangles; texstitch stitches only "
                         "triangle meshes");
    }
    VertexAttributes attrs;
    std::string err = read_vertex_attributes(gltf, prim, label, &attrs);
    if (!err.empty()) return err;
    out->name = label;
    out->material = prim.material;
    if (prim.material >= static_cast<int>(materials.size()))
        return gltf.fail(label + " refers to material " + std::to_string(prim.material) +
                         ", which does not exist");
    err = read_uv_sets(gltf, prim, label, attrs.count(), &out->uv_sets);
    if (!err.empty()) return err;
    if (prim.material >= 0) {
        err = check_material_uv_sets(
            gltf, label, materials[static_cast<std::size_t>(prim.material)], out->uv_sets.size());
        if (!err.empty()) return err;
    }
    err = read_skin_weights(gltf, prim, label, !joints.empty(), &attrs);
    if (!err.empty()) return err;
    std::vector<glm::vec4> vertex_tangents;
    err = pose_vertices(gltf, label, attrs, node_world, joints, out, &vertex_tangents);
    if (!err.empty()) return err;
    err = read_triangle_indices(gltf, prim, label, mode, attrs.count(), &out->indices);
    if (!err.empty()) return err;
    // A mirroring transform turns the winding around; keep geometric normals outward.
    const bool mirrored = !attrs.skinned && glm::determinant(glm::mat3(node_world)) < 0.0f;
    if (mirrored) {
        for (std::size_t t = 0; t + 2 < out->indices.size(); t += 3)
            std::swap(out->indices[t + 1], out->indices[t + 2]);
    }
    if (!vertex_tangents.empty()) {
        out->corner_tangents.reserve(out->indices.size());
        for (std::uint32_t v : out->indices) out->corner_tangents.push_back(vertex_tangents[v]);
    }
    return {};
}

// Every primitive of every mesh on the nodes in `order` (read_scene_nodes), in that order, into
// scene->primitives (read_primitive), each node posed by its `world` matrix and its skin's rest
// pose. scene->materials must be read. Returns "" or the first error, including a node whose mesh
// does not exist and more than limits.max_triangles triangles in all.
std::string read_primitives(const GltfReader& gltf, const std::vector<glm::mat4>& world,
                            const std::vector<int>& order, const LoadLimits& limits, Scene* scene) {
    const tinygltf::Model& m = gltf.model();
    std::uint64_t triangles = 0;
    for (int ni : order) {
        const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(ni)];
        if (node.mesh < 0) continue;
        if (node.mesh >= static_cast<int>(m.meshes.size()))
            return gltf.fail("node " + std::to_string(ni) + " refers to mesh " +
                             std::to_string(node.mesh) + ", which does not exist");
        const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(node.mesh)];
        const std::string mesh_label =
            "mesh '" + (mesh.name.empty() ? std::to_string(node.mesh) : mesh.name) + "'";
        std::vector<glm::mat4> joints;
        std::string err = read_skin_rest_pose(gltf, ni, world, &joints);
        if (!err.empty()) return err;
        for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            Primitive prim;
            err = read_primitive(gltf, mesh.primitives[pi],
                                 mesh_label + " primitive " + std::to_string(pi), scene->materials,
                                 world[static_cast<std::size_t>(ni)], joints, &prim);
            if (!err.empty()) return err;
            triangles += prim.indices.size() / 3;
            if (triangles > limits.max_triangles)
                return gltf.fail("more than " + std::to_string(limits.max_triangles) +
                                 " triangles");
            scene->primitives.push_back(std::move(prim));
        }
    }
    return {};
}

}  // namespace

std::string load_gltf(const std::string& path, Model* out, const LoadLimits& limits) {
    Model model;
    model.path = path;
    ParsedGltf file;
    std::string err = parse_gltf(path, limits, &file, &model.warnings);
    if (!err.empty()) return err;
    const GltfReader gltf(file.m, file_name(path), limits);
    Scene& scene = model.scene;
    std::vector<int> parent, order;
    std::vector<glm::mat4> world;
    err = read_images(gltf, path, file.base_dir, &file.capture.bytes, &model.images);
    if (err.empty()) err = read_materials(gltf, &model.images, &scene.materials);
    if (err.empty()) err = read_node_parents(gltf, &parent);
    if (err.empty()) err = read_node_matrices(gltf, parent, &world);
    if (err.empty()) err = read_scene_nodes(gltf, parent, &order);
    if (err.empty()) err = read_primitives(gltf, world, order, limits, &scene);
    if (!err.empty()) return err;
    if (scene.primitives.empty()) return gltf.fail("the scene has no triangle meshes");
    const bool any_uv = std::any_of(scene.primitives.begin(), scene.primitives.end(),
                                    [](const Primitive& p) { return !p.uv_sets.empty(); });
    if (!any_uv)
        return gltf.fail("no mesh has texture coordinates, so there is no texture to stitch into");
    err = finish_images(gltf.name(), &model, limits);
    if (!err.empty()) return err;
    *out = std::move(model);
    return {};
}

}  // namespace texstitch::io
