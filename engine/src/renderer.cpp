#include "texstitch/engine/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "shaders.h"
#include "texstitch/tangents.h"

namespace texstitch::engine {

namespace {

GLuint compile(GLenum kind, const char* source, std::string* error) {
    const GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        *error = std::string(kind == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
        glDeleteShader(s);
        return 0;
    }
    return s;
}

float to_srgb(float l) {
    l = l < 0.0f ? 0.0f : (l > 1.0f ? 1.0f : l);
    return l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

GLint wrap_of(Wrap w) {
    switch (w) {
        case Wrap::ClampToEdge:
            return GL_CLAMP_TO_EDGE;
        case Wrap::MirroredRepeat:
            return GL_MIRRORED_REPEAT;
        default:
            return GL_REPEAT;
    }
}

}  // namespace

std::vector<std::uint8_t> to_display_rgba8(const Image& img, const Rect& r, bool as_data) {
    std::vector<std::uint8_t> out;
    to_display_rgba8(img, r, as_data, &out);
    return out;
}

void to_display_rgba8(const Image& img, const Rect& r, bool as_data,
                      std::vector<std::uint8_t>* out_buffer) {
    // Grown, never shrunk: a reused buffer is neither zeroed again nor page-faulted again.
    const std::size_t bytes = static_cast<std::size_t>(r.x1 - r.x0) * (r.y1 - r.y0) * 4;
    if (out_buffer->size() < bytes) out_buffer->resize(bytes);
    std::uint8_t* out = out_buffer->data();
    const int n = img.channels;
    const bool encode = !as_data && img.encoding == Encoding::Linear;
    std::size_t o = 0;
    if (img.type == PixelType::U8 && !encode && n >= 3) {
        // The common case (8-bit RGB or RGBA, stored as displayed): copy the bytes.
        for (int y = r.y0; y < r.y1; ++y) {
            const std::uint8_t* src =
                img.pixels.data() + (static_cast<std::size_t>(y) * img.width + r.x0) * n;
            for (int x = r.x0; x < r.x1; ++x, src += n, o += 4) {
                out[o] = src[0];
                out[o + 1] = src[1];
                out[o + 2] = src[2];
                out[o + 3] = n == 4 ? src[3] : 255;
            }
        }
        return;
    }
    for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            const std::size_t i =
                (static_cast<std::size_t>(y) * img.width + x) * static_cast<std::size_t>(n);
            float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
            for (int c = 0; c < n; ++c) {
                switch (img.type) {
                    case PixelType::U8:
                        v[c] = img.pixels[i + c] / 255.0f;
                        break;
                    case PixelType::U16: {
                        std::uint16_t s;
                        std::memcpy(&s, img.pixels.data() + (i + c) * 2, 2);
                        v[c] = s / 65535.0f;
                        break;
                    }
                    case PixelType::F32:
                        std::memcpy(&v[c], img.pixels.data() + (i + c) * 4, 4);
                        break;
                }
            }
            float rgba[4];
            if (n <= 2) {
                rgba[0] = rgba[1] = rgba[2] = v[0];
                rgba[3] = n == 2 ? v[1] : 1.0f;
            } else {
                rgba[0] = v[0];
                rgba[1] = v[1];
                rgba[2] = v[2];
                rgba[3] = n == 4 ? v[3] : 1.0f;
            }
            for (int c = 0; c < 4; ++c) {
                const float e = (encode && c < 3) ? to_srgb(rgba[c]) : rgba[c];
                out[o++] = static_cast<std::uint8_t>(
                    std::lround((e < 0.0f ? 0.0f : (e > 1.0f ? 1.0f : e)) * 255.0f));
            }
        }
    }
}

namespace {

GLuint link_program(const char* vertex, const char* fragment, std::string* error) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, error);
    if (!vs) return 0;
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, error);
    if (!fs) {
        glDeleteShader(vs);
        return 0;
    }
    const GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        glDeleteProgram(p);
        *error = std::string("shader link: ") + log;
        return 0;
    }
    return p;
}

// Overlay vertices: position, uv, sRGB colour with alpha. The overlay program reads the uv and
// colour from locations 14 and 15 so that it can also draw the meshes' own vertex arrays (whose
// locations 1-7 hold other attributes) with a constant colour.
struct OverlayVertex {
    glm::vec3 position;
    glm::vec2 uv;
    glm::vec4 colour;
};
constexpr GLuint kOverlayUv = 14, kOverlayColour = 15;  // past the meshes' 0-7 (overlay.vert)

GLuint upload_texture(const Image& img, bool as_data) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    const std::vector<std::uint8_t> rgba =
        to_display_rgba8(img, Rect{0, 0, img.width, img.height}, as_data);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, as_data ? GL_RGBA8 : GL_SRGB8_ALPHA8, img.width, img.height, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return tex;
}

const TextureBinding* binding_of(const Scene& scene, int material, Channel channel) {
    if (material < 0 || material >= static_cast<int>(scene.materials.size())) return nullptr;
    const TextureBinding& b =
        scene.materials[static_cast<std::size_t>(material)].channels[static_cast<int>(channel)];
    return b.image >= 0 ? &b : nullptr;
}

glm::vec2 uv_of(const Primitive& p, const TextureBinding* b, std::size_t v) {
    if (!b || b->uv_set >= static_cast<int>(p.uv_sets.size())) return glm::vec2(0.0f);
    return glm::vec2(b->uv_transform *
                     glm::vec3(p.uv_sets[static_cast<std::size_t>(b->uv_set)][v], 1.0f));
}

}  // namespace

struct Renderer::Impl {
    GLuint program = 0;
    GLint u_view_projection = -1, u_base_color = -1, u_has_texture = -1, u_base_factor = -1,
          u_lit = -1, u_eye = -1, u_normal_map = -1, u_has_normal_map = -1;
    // Metallic-roughness, occlusion and emissive: samplers on units 2, 3, 4, and their flags.
    GLint u_extra[3] = {-1, -1, -1}, u_has_extra[3] = {-1, -1, -1};
    GLuint overlay = 0;
    GLint o_matrix = -1, o_texture = -1, o_texture_mode = -1, o_tint = -1;
    GLuint stream_vao = 0, stream_vbo = 0;  // overlay geometry, refilled per draw
    struct Mesh {
        GLuint vao = 0, vbo = 0, ebo = 0;
        GLsizei count = 0;
        int material = -1;
    };
    std::vector<Mesh> meshes;
    std::vector<GLuint> textures;  // per image, 0 when not uploaded
    std::vector<bool> data_image;  // per image: sampled as data (raw values)
    std::vector<Material> materials;
    std::vector<std::vector<OverlayVertex>> uv_lines;  // per image: UV wireframe in uv space
    std::vector<OverlayVertex> highlight;              // tinted triangles
    std::vector<std::vector<glm::vec3>> positions;     // per primitive, for highlights
    std::vector<std::vector<std::uint32_t>> indices;
    std::vector<std::pair<GLuint, glm::ivec2>> details;  // id -> texture, size (0 = freed)
    std::vector<std::uint8_t> upload;                    // reused by update_image
    struct Draft {
        GLuint texture = 0;
        int width = 0, height = 0;
        bool shown = false;
    };
    std::vector<Draft> drafts;  // per image
    // The texture an image is drawn with: its draft while one is shown.
    GLuint shown(int image) const {
        if (image < 0 || image >= static_cast<int>(textures.size())) return 0;
        const std::size_t i = static_cast<std::size_t>(image);
        return i < drafts.size() && drafts[i].shown ? drafts[i].texture : textures[i];
    }
    GLuint view_fbo = 0, view_texture = 0;
    int view_w = 0, view_h = 0;
    glm::vec3 lo{0.0f}, hi{0.0f};

    void clear() {
        for (Mesh& m : meshes) {
            glDeleteVertexArrays(1, &m.vao);
            glDeleteBuffers(1, &m.vbo);
            glDeleteBuffers(1, &m.ebo);
        }
        meshes.clear();
        for (GLuint t : textures)
            if (t) glDeleteTextures(1, &t);
        textures.clear();
        for (Draft& d : drafts)
            if (d.texture) glDeleteTextures(1, &d.texture);
        drafts.clear();
        data_image.clear();
        uv_lines.clear();
        highlight.clear();
        positions.clear();
        indices.clear();
    }

    void stream(const std::vector<OverlayVertex>& v) {
        glBindVertexArray(stream_vao);
        glBindBuffer(GL_ARRAY_BUFFER, stream_vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(OverlayVertex)),
                     v.data(), GL_STREAM_DRAW);
    }

    void use_overlay(const glm::mat4& matrix, GLuint texture, int mode, glm::vec4 tint) {
        glUseProgram(overlay);
        glUniformMatrix4fv(o_matrix, 1, GL_FALSE, glm::value_ptr(matrix));
        glUniform1i(o_texture, 0);
        glUniform1i(o_texture_mode, texture ? mode : 0);
        glUniform4f(o_tint, tint.r, tint.g, tint.b, tint.a);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
    }

    void draw_stream(GLenum mode, const std::vector<OverlayVertex>& v) {
        if (v.empty()) return;
        stream(v);
        glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
    }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}

Renderer::~Renderer() {
    Impl& m = *impl_;
    m.clear();
    for (auto& d : m.details)
        if (d.first) glDeleteTextures(1, &d.first);
    if (m.view_fbo) glDeleteFramebuffers(1, &m.view_fbo);
    if (m.view_texture) glDeleteTextures(1, &m.view_texture);
    if (m.stream_vao) glDeleteVertexArrays(1, &m.stream_vao);
    if (m.stream_vbo) glDeleteBuffers(1, &m.stream_vbo);
    if (m.program) glDeleteProgram(m.program);
    if (m.overlay) glDeleteProgram(m.overlay);
}

std::string Renderer::init() {
    std::string error;
    Impl& m = *impl_;
    m.program = link_program(shaders::kMeshVert, shaders::kMeshFrag, &error);
    if (!m.program) return error;
    m.overlay = link_program(shaders::kOverlayVert, shaders::kOverlayFrag, &error);
    if (!m.overlay) return error;
    const GLuint p = m.program;
    m.u_view_projection = glGetUniformLocation(p, "u_view_projection");
    m.u_base_color = glGetUniformLocation(p, "u_base_color");
    m.u_has_texture = glGetUniformLocation(p, "u_has_texture");
    m.u_normal_map = glGetUniformLocation(p, "u_normal_map");
    m.u_has_normal_map = glGetUniformLocation(p, "u_has_normal_map");
    const char* extra[3][2] = {{"u_metal_rough", "u_has_metal_rough"},
                               {"u_occlusion", "u_has_occlusion"},
                               {"u_emissive", "u_has_emissive"}};
    for (int e = 0; e < 3; ++e) {
        m.u_extra[e] = glGetUniformLocation(p, extra[e][0]);
        m.u_has_extra[e] = glGetUniformLocation(p, extra[e][1]);
    }
    m.u_base_factor = glGetUniformLocation(p, "u_base_factor");
    m.u_lit = glGetUniformLocation(p, "u_lit");
    m.u_eye = glGetUniformLocation(p, "u_eye");
    m.o_matrix = glGetUniformLocation(m.overlay, "u_matrix");
    m.o_texture = glGetUniformLocation(m.overlay, "u_texture");
    m.o_texture_mode = glGetUniformLocation(m.overlay, "u_texture_mode");
    m.o_tint = glGetUniformLocation(m.overlay, "u_tint");
    glGenVertexArrays(1, &m.stream_vao);
    glGenBuffers(1, &m.stream_vbo);
    glBindVertexArray(m.stream_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.stream_vbo);
    const GLsizei stride = sizeof(OverlayVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(OverlayVertex, position)));
    glEnableVertexAttribArray(kOverlayUv);
    glVertexAttribPointer(kOverlayUv, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(OverlayVertex, uv)));
    glEnableVertexAttribArray(kOverlayColour);
    glVertexAttribPointer(kOverlayColour, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(OverlayVertex, colour)));
    glBindVertexArray(0);
    return {};
}

void Renderer::set_scene(const Scene& scene, const std::vector<Image>& images) {
    Impl& m = *impl_;
    m.clear();
    m.materials = scene.materials;
    m.lo = glm::vec3(1e30f);
    m.hi = glm::vec3(-1e30f);
    const std::size_t image_count = std::max(images.size(), scene.image_sizes.size());
    m.data_image.assign(image_count, false);
    m.uv_lines.assign(image_count, {});
    for (const Material& mat : scene.materials) {
        for (int c = 0; c < kChannelCount; ++c) {
            const int img = mat.channels[static_cast<std::size_t>(c)].image;
            if (img >= 0 && img < static_cast<int>(image_count) &&
                !is_colour_channel(static_cast<Channel>(c)))
                m.data_image[static_cast<std::size_t>(img)] = true;
        }
    }
    for (const Primitive& p : scene.primitives) {
        const TextureBinding* base = binding_of(scene, p.material, Channel::BaseColor);
        const TextureBinding* normal = binding_of(scene, p.material, Channel::Normal);
        const TextureBinding* metal_rough =
            binding_of(scene, p.material, Channel::MetallicRoughness);
        const TextureBinding* occlusion = binding_of(scene, p.material, Channel::Occlusion);
        const TextureBinding* emissive = binding_of(scene, p.material, Channel::Emissive);
        // A normal-mapped primitive is drawn per corner with the tangent frame the stitch uses
        // (the file's, or generated the same way), so the relief shows as it was stamped.
        std::vector<glm::vec4> tangents;
        if (normal) {
            tangents = p.corner_tangents.size() == p.indices.size()
                           ? p.corner_tangents
                           : generate_corner_tangents(p, normal->uv_set);
            if (tangents.size() != p.indices.size()) tangents.clear();
        }
        const bool per_corner = !tangents.empty();
        std::vector<float> vertices;
        std::vector<std::uint32_t> draw_indices;
        const std::size_t count = per_corner ? p.indices.size() : p.positions.size();
        vertices.reserve(count * 20);
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t v = per_corner ? p.indices[k] : k;
            const glm::vec3 pos = p.positions[v];
            m.lo = glm::min(m.lo, pos);
            m.hi = glm::max(m.hi, pos);
            const glm::vec3 n =
                p.normals.size() == p.positions.size() ? p.normals[v] : glm::vec3(0.0f, 1.0f, 0.0f);
            const glm::vec2 uv = uv_of(p, base, v);
            const glm::vec2 nuv = uv_of(p, normal, v);
            const glm::vec4 t = per_corner ? tangents[k] : glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
            const glm::vec2 muv = uv_of(p, metal_rough, v), ouv = uv_of(p, occlusion, v),
                            euv = uv_of(p, emissive, v);
            vertices.insert(vertices.end(),
                            {pos.x, pos.y, pos.z, n.x, n.y,   n.z,   uv.x,  uv.y,  nuv.x, nuv.y,
                             t.x,   t.y,   t.z,   t.w, muv.x, muv.y, ouv.x, ouv.y, euv.x, euv.y});
        }
        if (per_corner) {
            draw_indices.resize(p.indices.size());
            for (std::size_t k = 0; k < draw_indices.size(); ++k)
                draw_indices[k] = static_cast<std::uint32_t>(k);
        }
        const std::vector<std::uint32_t>& element_indices = per_corner ? draw_indices : p.indices;
        // The UV wireframe of every image this primitive samples, each edge once per triangle.
        if (p.material >= 0 && p.material < static_cast<int>(scene.materials.size())) {
            std::vector<int> seen;
            for (int c = 0; c < kChannelCount; ++c) {
                const TextureBinding* b = binding_of(scene, p.material, static_cast<Channel>(c));
                if (!b || b->image >= static_cast<int>(image_count) ||
                    std::find(seen.begin(), seen.end(), b->image) != seen.end())
                    continue;
                seen.push_back(b->image);
                std::vector<OverlayVertex>& lines = m.uv_lines[static_cast<std::size_t>(b->image)];
                for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
                    for (int e = 0; e < 3; ++e) {
                        const glm::vec2 a = uv_of(p, b, p.indices[t + static_cast<std::size_t>(e)]);
                        const glm::vec2 z =
                            uv_of(p, b, p.indices[t + static_cast<std::size_t>((e + 1) % 3)]);
                        lines.push_back({glm::vec3(a, 0.0f), a, glm::vec4(1.0f)});
                        lines.push_back({glm::vec3(z, 0.0f), z, glm::vec4(1.0f)});
                    }
                }
            }
        }
        m.positions.push_back(p.positions);
        m.indices.push_back(p.indices);
        Impl::Mesh mesh;
        mesh.material = p.material;
        mesh.count = static_cast<GLsizei>(p.indices.size());
        glGenVertexArrays(1, &mesh.vao);
        glBindVertexArray(mesh.vao);
        glGenBuffers(1, &mesh.vbo);
        glBindBuffer(GL_ARRAY_BUFFER, mesh.vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                     vertices.data(), GL_STATIC_DRAW);
        glGenBuffers(1, &mesh.ebo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.ebo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>(element_indices.size() * sizeof(std::uint32_t)),
                     element_indices.data(), GL_STATIC_DRAW);
        const GLsizei stride = 20 * sizeof(float);
        const GLuint sizes[8] = {3, 3, 2, 2, 4, 2, 2, 2};
        std::size_t offset = 0;
        for (GLuint a = 0; a < 8; ++a) {
            glEnableVertexAttribArray(a);
            glVertexAttribPointer(a, static_cast<GLint>(sizes[a]), GL_FLOAT, GL_FALSE, stride,
                                  reinterpret_cast<const void*>(offset * sizeof(float)));
            offset += sizes[a];
        }
        glBindVertexArray(0);
        m.meshes.push_back(mesh);
    }
    if (m.lo.x > m.hi.x) m.lo = m.hi = glm::vec3(0.0f);
    m.textures.assign(image_count, 0);
    for (std::size_t i = 0; i < images.size(); ++i) {
        if (!validate_image(images[i]).empty()) continue;
        m.textures[i] = upload_texture(images[i], m.data_image[i]);
    }
}

void Renderer::update_image(int image, const Image& pixels, const Rect& dirty) {
    update_image(image, pixels, std::vector<Rect>{dirty});
}

void Renderer::update_image(int image, const Image& pixels, const std::vector<Rect>& dirty) {
    Impl& m = *impl_;
    if (image < 0 || image >= static_cast<int>(m.textures.size()) ||
        !m.textures[static_cast<std::size_t>(image)])
        return;
    glBindTexture(GL_TEXTURE_2D, m.textures[static_cast<std::size_t>(image)]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    bool any = false;
    for (const Rect& d : dirty) {
        const Rect r = rect_intersection(d, Rect{0, 0, pixels.width, pixels.height});
        if (r.empty()) continue;
        to_display_rgba8(pixels, r, m.data_image[static_cast<std::size_t>(image)], &m.upload);
        glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RGBA,
                        GL_UNSIGNED_BYTE, m.upload.data());
        any = true;
    }
    if (any) glGenerateMipmap(GL_TEXTURE_2D);  // once, after every rect is in
}

void Renderer::update_draft(int image, const Image& draft, const std::vector<Rect>& dirty) {
    Impl& m = *impl_;
    if (image < 0 || image >= static_cast<int>(m.textures.size()) || !validate_image(draft).empty())
        return;
    if (m.drafts.size() < m.textures.size()) m.drafts.resize(m.textures.size());
    Impl::Draft& d = m.drafts[static_cast<std::size_t>(image)];
    if (!d.texture || d.width != draft.width || d.height != draft.height) {
        if (d.texture) glDeleteTextures(1, &d.texture);
        d.texture = upload_texture(draft, m.data_image[static_cast<std::size_t>(image)]);
        d.width = draft.width;
        d.height = draft.height;
    } else {
        glBindTexture(GL_TEXTURE_2D, d.texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (const Rect& dr : dirty) {
            const Rect r = rect_intersection(dr, Rect{0, 0, draft.width, draft.height});
            if (r.empty()) continue;
            to_display_rgba8(draft, r, m.data_image[static_cast<std::size_t>(image)], &m.upload);
            glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RGBA,
                            GL_UNSIGNED_BYTE, m.upload.data());
        }
        glGenerateMipmap(GL_TEXTURE_2D);
    }
    d.shown = true;
}

void Renderer::clear_drafts() {
    for (Impl::Draft& d : impl_->drafts) d.shown = false;
}

bool Renderer::has_draft(int image) const {
    const Impl& m = *impl_;
    return image >= 0 && image < static_cast<int>(m.drafts.size()) &&
           m.drafts[static_cast<std::size_t>(image)].shown;
}

unsigned Renderer::texture_of(int image) const {
    const Impl& m = *impl_;
    return image >= 0 && image < static_cast<int>(m.textures.size())
               ? m.textures[static_cast<std::size_t>(image)]
               : 0u;
}

bool Renderer::is_data_image(int image) const {
    const Impl& m = *impl_;
    return image >= 0 && image < static_cast<int>(m.data_image.size()) &&
           m.data_image[static_cast<std::size_t>(image)];
}

int Renderer::add_detail(const Image& detail) {
    Impl& m = *impl_;
    if (!validate_image(detail).empty()) return -1;
    const GLuint tex = upload_texture(detail, false);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    m.details.push_back({tex, glm::ivec2(detail.width, detail.height)});
    return static_cast<int>(m.details.size()) - 1;
}

void Renderer::remove_detail(int id) {
    Impl& m = *impl_;
    if (id < 0 || id >= static_cast<int>(m.details.size())) return;
    GLuint& tex = m.details[static_cast<std::size_t>(id)].first;
    if (tex) glDeleteTextures(1, &tex);
    tex = 0;
}

void Renderer::set_highlight(const std::vector<FaceRef>& faces) {
    Impl& m = *impl_;
    m.highlight.clear();
    const glm::vec4 colour(1.0f, 0.45f, 0.1f, 0.55f);
    for (const FaceRef& f : faces) {
        if (f.primitive >= m.indices.size()) continue;
        const std::vector<std::uint32_t>& idx = m.indices[f.primitive];
        const std::vector<glm::vec3>& pos = m.positions[f.primitive];
        const std::size_t t = static_cast<std::size_t>(f.triangle) * 3;
        if (t + 2 >= idx.size()) continue;
        for (int k = 0; k < 3; ++k)
            m.highlight.push_back({pos[idx[t + static_cast<std::size_t>(k)]], {}, colour});
    }
}

namespace {

void add_line(std::vector<OverlayVertex>& out, glm::vec3 a, glm::vec3 b, glm::vec4 colour) {
    out.push_back({a, {}, colour});
    out.push_back({b, {}, colour});
}

// Grid lines on the plane under the model, spaced by a power of ten that gives about ten cells.
std::vector<OverlayVertex> grid_lines(glm::vec3 lo, glm::vec3 hi) {
    std::vector<OverlayVertex> out;
    const float extent = std::max(std::max(hi.x - lo.x, hi.z - lo.z), 1e-3f);
    const float step = std::pow(10.0f, std::floor(std::log10(extent * 0.25f)));
    const int half = static_cast<int>(std::ceil(extent / step)) + 1;
    const glm::vec3 c(std::round(0.5f * (lo.x + hi.x) / step) * step, lo.y,
                      std::round(0.5f * (lo.z + hi.z) / step) * step);
    for (int i = -half; i <= half; ++i) {
        const float o = static_cast<float>(i) * step;
        const float a = i == 0 ? 0.55f : 0.25f;
        const float r = static_cast<float>(half) * step;
        add_line(out, c + glm::vec3(o, 0.0f, -r), c + glm::vec3(o, 0.0f, r),
                 glm::vec4(0.7f, 0.7f, 0.7f, a));
        add_line(out, c + glm::vec3(-r, 0.0f, o), c + glm::vec3(r, 0.0f, o),
                 glm::vec4(0.7f, 0.7f, 0.7f, a));
    }
    return out;
}

}  // namespace

void Renderer::draw(const OrbitCamera& camera, int width, int height, const ViewSettings& view) {
    draw(camera, Viewport{0, 0, width, height}, view, {});
}

void Renderer::draw(const OrbitCamera& camera, const Viewport& vp, const ViewSettings& view,
                    const std::vector<BoxOverlay>& boxes) {
    Impl& m = *impl_;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp.x, vp.y, vp.width, vp.height);
    // The background is given in sRGB, and the framebuffer holds sRGB bytes (see mesh.frag).
    glClearColor(view.background.r, view.background.g, view.background.b, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (view.wireframe) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
    }
    const glm::mat4 vpm = camera.view_projection();
    glUseProgram(m.program);
    glUniformMatrix4fv(m.u_view_projection, 1, GL_FALSE, glm::value_ptr(vpm));
    const glm::vec3 eye = camera.eye();
    glUniform3f(m.u_eye, eye.x, eye.y, eye.z);
    glUniform1i(m.u_lit, view.lit ? 1 : 0);
    glUniform1i(m.u_base_color, 0);
    glUniform1i(m.u_normal_map, 1);
    for (int e = 0; e < 3; ++e) glUniform1i(m.u_extra[e], 2 + e);
    for (const Impl::Mesh& mesh : m.meshes) {
        const Material* mat =
            mesh.material >= 0 && mesh.material < static_cast<int>(m.materials.size())
                ? &m.materials[static_cast<std::size_t>(mesh.material)]
                : nullptr;
        const glm::vec4 factor = mat ? mat->base_color_factor : glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
        glUniform4f(m.u_base_factor, factor.r, factor.g, factor.b, factor.a);
        bool has[5] = {false, false, false, false, false};
        const Channel channels[5] = {Channel::BaseColor, Channel::Normal,
                                     Channel::MetallicRoughness, Channel::Occlusion,
                                     Channel::Emissive};
        for (int unit = 0; unit < 5; ++unit) {
            const TextureBinding* b =
                mat ? &mat->channels[static_cast<int>(channels[unit])] : nullptr;
            const GLuint tex = b ? m.shown(b->image) : 0;
            glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
            glBindTexture(GL_TEXTURE_2D, tex);
            if (tex) {
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap_of(b->wrap_s));
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap_of(b->wrap_t));
            }
            has[unit] = tex != 0;
        }
        glUniform1i(m.u_has_texture, has[0] ? 1 : 0);
        glUniform1i(m.u_has_normal_map, has[1] ? 1 : 0);
        for (int e = 0; e < 3; ++e) glUniform1i(m.u_has_extra[e], has[2 + e] ? 1 : 0);
        glBindVertexArray(mesh.vao);
        glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
    }
    for (int unit = 4; unit >= 1; --unit) {
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_POLYGON_OFFSET_FILL);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);
    if (view.wireframe) {
        m.use_overlay(vpm, 0, 0, glm::vec4(1.0f));
        glVertexAttrib4f(kOverlayColour, 0.05f, 0.05f, 0.05f, 0.6f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        for (const Impl::Mesh& mesh : m.meshes) {
            glBindVertexArray(mesh.vao);
            glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
        }
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    if (view.grid) {
        m.use_overlay(vpm, 0, 0, glm::vec4(1.0f));
        m.draw_stream(GL_LINES, grid_lines(m.lo, m.hi));
    }
    if (!m.highlight.empty()) {
        m.use_overlay(vpm, 0, 0, glm::vec4(1.0f));
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-1.0f, -1.0f);
        m.draw_stream(GL_TRIANGLES, m.highlight);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }

    for (const BoxOverlay& o : boxes) {
        const glm::mat3 r = glm::mat3_cast(glm::normalize(o.box.rotation));
        const glm::vec3 h = 0.5f * o.box.size;
        auto corner = [&](float x, float y, float z) {
            return o.box.center + r * glm::vec3(x * h.x, y * h.y, z * h.z);
        };
        const glm::vec4 edge =
            o.selected ? glm::vec4(1.0f, 0.78f, 0.2f, 1.0f) : glm::vec4(0.75f, 0.8f, 0.9f, 0.8f);
        // Translucent sides, then the detail on the front face, both depth-tested.
        std::vector<OverlayVertex> sides;
        const glm::vec4 side_colour(0.55f, 0.7f, 1.0f, o.selected ? 0.12f : 0.07f);
        const int faces[6][4][3] = {{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}},
                                    {{-1, -1, -1}, {-1, 1, -1}, {-1, 1, 1}, {-1, -1, 1}},
                                    {{1, -1, -1}, {1, -1, 1}, {1, 1, 1}, {1, 1, -1}},
                                    {{-1, -1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, -1, -1}},
                                    {{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}},
                                    {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}};
        for (const auto& f : faces) {
            const int order[6] = {0, 1, 2, 0, 2, 3};
            for (int k : order) {
                const auto& c = f[k];
                sides.push_back({corner(static_cast<float>(c[0]), static_cast<float>(c[1]),
                                        static_cast<float>(c[2])),
                                 {},
                                 side_colour});
            }
        }
        m.use_overlay(vpm, 0, 0, glm::vec4(1.0f));
        m.draw_stream(GL_TRIANGLES, sides);
        const GLuint detail = o.detail >= 0 && o.detail < static_cast<int>(m.details.size())
                                  ? m.details[static_cast<std::size_t>(o.detail)].first
                                  : 0;
        // The detail shows on the front face only from the front: seen from behind it would
        // read mirrored.
        const bool from_front = glm::dot(camera.eye() - corner(0, 0, 1), r[2]) > 0.0f;
        if (detail && from_front) {
            // Detail st: s = 0 at the left (-X), t = 0 at the top (+Y), seen from the front.
            const glm::vec4 white(1.0f);
            const std::vector<OverlayVertex> front = {
                {corner(-1, 1, 1), {0, 0}, white}, {corner(1, 1, 1), {1, 0}, white},
                {corner(1, -1, 1), {1, 1}, white}, {corner(-1, 1, 1), {0, 0}, white},
                {corner(1, -1, 1), {1, 1}, white}, {corner(-1, -1, 1), {0, 1}, white}};
            // Faint, so that the stamped result under it stays visible: the box shows what it
            // projects, the model shows what it got.
            m.use_overlay(vpm, detail, 1, glm::vec4(1.0f, 1.0f, 1.0f, 0.3f));
            glDisable(GL_DEPTH_TEST);
            m.draw_stream(GL_TRIANGLES, front);
            glEnable(GL_DEPTH_TEST);
        }
        // Edges and the projection arrow are always visible.
        std::vector<OverlayVertex> lines;
        const int edges[12][2][3] = {
            {{-1, -1, -1}, {1, -1, -1}}, {{1, -1, -1}, {1, 1, -1}}, {{1, 1, -1}, {-1, 1, -1}},
            {{-1, 1, -1}, {-1, -1, -1}}, {{-1, -1, 1}, {1, -1, 1}}, {{1, -1, 1}, {1, 1, 1}},
            {{1, 1, 1}, {-1, 1, 1}},     {{-1, 1, 1}, {-1, -1, 1}}, {{-1, -1, -1}, {-1, -1, 1}},
            {{1, -1, -1}, {1, -1, 1}},   {{1, 1, -1}, {1, 1, 1}},   {{-1, 1, -1}, {-1, 1, 1}}};
        for (const auto& e : edges) {
            add_line(lines,
                     corner(static_cast<float>(e[0][0]), static_cast<float>(e[0][1]),
                            static_cast<float>(e[0][2])),
                     corner(static_cast<float>(e[1][0]), static_cast<float>(e[1][1]),
                            static_cast<float>(e[1][2])),
                     e[0][2] == 1 && e[1][2] == 1 ? edge : edge * glm::vec4(1, 1, 1, 0.6f));
        }
        const glm::vec4 arrow(1.0f, 0.35f, 0.35f, 1.0f);
        const glm::vec3 tip = corner(0, 0, -1);
        add_line(lines, corner(0, 0, 1), tip, arrow);
        const float head = 0.15f * std::min(h.x, h.y);
        for (int s = -1; s <= 1; s += 2) {
            add_line(lines, tip,
                     tip + r * glm::vec3(static_cast<float>(s) * head, 0.0f, 2.0f * head), arrow);
            add_line(lines, tip,
                     tip + r * glm::vec3(0.0f, static_cast<float>(s) * head, 2.0f * head), arrow);
        }
        // A wrap stitch's outline on the surface, in the front face's colour.
        for (std::size_t i = 0; i + 1 < o.outline.size(); i += 2)
            add_line(lines, o.outline[i], o.outline[i + 1], edge);
        glDisable(GL_DEPTH_TEST);
        m.use_overlay(vpm, 0, 0, glm::vec4(1.0f));
        m.draw_stream(GL_LINES, lines);
        glEnable(GL_DEPTH_TEST);
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
    glUseProgram(0);
}

unsigned Renderer::render_texture_view(int image, glm::vec2 uv_min, glm::vec2 uv_max, int width,
                                       int height, bool wireframe) {
    Impl& m = *impl_;
    if (width <= 0 || height <= 0) return 0;
    if (!m.view_fbo) glGenFramebuffers(1, &m.view_fbo);
    if (!m.view_texture || m.view_w != width || m.view_h != height) {
        if (!m.view_texture) glGenTextures(1, &m.view_texture);
        glBindTexture(GL_TEXTURE_2D, m.view_texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        m.view_w = width;
        m.view_h = height;
    }
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    GLint previous_viewport[4];
    glGetIntegerv(GL_VIEWPORT, previous_viewport);
    glBindFramebuffer(GL_FRAMEBUFFER, m.view_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m.view_texture, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.12f, 0.12f, 0.13f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    // uv_min.y lands on GL row 0, so the texture's first row is the top of the picture.
    const glm::mat4 matrix(glm::vec4(2.0f / (uv_max.x - uv_min.x), 0, 0, 0),
                           glm::vec4(0, 2.0f / (uv_max.y - uv_min.y), 0, 0), glm::vec4(0, 0, 1, 0),
                           glm::vec4(-(uv_max.x + uv_min.x) / (uv_max.x - uv_min.x),
                                     -(uv_max.y + uv_min.y) / (uv_max.y - uv_min.y), 0, 1));
    const GLuint tex = m.shown(image);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    if (tex) {
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        const glm::vec4 w(1.0f);
        const std::vector<OverlayVertex> quad = {{{0, 0, 0}, {0, 0}, w}, {{1, 0, 0}, {1, 0}, w},
                                                 {{1, 1, 0}, {1, 1}, w}, {{0, 0, 0}, {0, 0}, w},
                                                 {{1, 1, 0}, {1, 1}, w}, {{0, 1, 0}, {0, 1}, w}};
        m.use_overlay(matrix, tex, is_data_image(image) ? 2 : 1, glm::vec4(1.0f));
        m.draw_stream(GL_TRIANGLES, quad);
    }
    if (wireframe && image >= 0 && image < static_cast<int>(m.uv_lines.size())) {
        m.use_overlay(matrix, 0, 0, glm::vec4(0.3f, 1.0f, 0.5f, 0.45f));
        m.draw_stream(GL_LINES, m.uv_lines[static_cast<std::size_t>(image)]);
    }
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    glViewport(previous_viewport[0], previous_viewport[1], previous_viewport[2],
               previous_viewport[3]);
    return m.view_texture;
}

glm::vec3 Renderer::bounds_min() const {
    return impl_->lo;
}
glm::vec3 Renderer::bounds_max() const {
    return impl_->hi;
}

namespace {

Image rgba8_image(int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    img.channels = 4;
    img.pixels.resize(static_cast<std::size_t>(width) * height * 4);
    return img;
}

}  // namespace

Image read_texture(unsigned texture, int width, int height) {
    Image img = rgba8_image(width, height);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
    return img;
}

Image read_framebuffer(int width, int height) {
    Image img = rgba8_image(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
    // GL's row 0 is the bottom; images keep the top first.
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    std::vector<std::uint8_t> tmp(row);
    for (int y = 0; y < height / 2; ++y) {
        std::uint8_t* a = img.pixels.data() + static_cast<std::size_t>(y) * row;
        std::uint8_t* b = img.pixels.data() + static_cast<std::size_t>(height - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return img;
}

}  // namespace texstitch::engine
