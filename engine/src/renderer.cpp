#include "texstitch/engine/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "shaders.h"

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

std::vector<std::uint8_t> to_display_rgba8(const Image& img, const Rect& r) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(r.x1 - r.x0) * (r.y1 - r.y0) * 4);
    const int n = img.channels;
    const bool encode = img.encoding == Encoding::Linear;
    std::size_t o = 0;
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
    return out;
}

struct Renderer::Impl {
    GLuint program = 0;
    GLint u_view_projection = -1, u_base_color = -1, u_has_texture = -1, u_base_factor = -1,
          u_lit = -1, u_eye = -1;
    struct Mesh {
        GLuint vao = 0, vbo = 0, ebo = 0;
        GLsizei count = 0;
        int material = -1;
    };
    std::vector<Mesh> meshes;
    std::vector<GLuint> textures;  // per image, 0 when not uploaded
    std::vector<Material> materials;
    glm::vec3 lo{0.0f}, hi{0.0f};

    void clear() {
        for (Mesh& m : meshes) {
            glDeleteVertexArrays(1, &m.vao);
            glDeleteBuffers(1, &m.vbo);
            glDeleteBuffers(1, &m.ebo);
        }
        meshes.clear();
        if (!textures.empty())
            glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
        textures.clear();
    }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}

Renderer::~Renderer() {
    impl_->clear();
    if (impl_->program) glDeleteProgram(impl_->program);
}

std::string Renderer::init() {
    std::string error;
    const GLuint vs = compile(GL_VERTEX_SHADER, shaders::kMeshVert, &error);
    if (!vs) return error;
    const GLuint fs = compile(GL_FRAGMENT_SHADER, shaders::kMeshFrag, &error);
    if (!fs) {
        glDeleteShader(vs);
        return error;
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
        return std::string("shader link: ") + log;
    }
    Impl& m = *impl_;
    m.program = p;
    m.u_view_projection = glGetUniformLocation(p, "u_view_projection");
    m.u_base_color = glGetUniformLocation(p, "u_base_color");
    m.u_has_texture = glGetUniformLocation(p, "u_has_texture");
    m.u_base_factor = glGetUniformLocation(p, "u_base_factor");
    m.u_lit = glGetUniformLocation(p, "u_lit");
    m.u_eye = glGetUniformLocation(p, "u_eye");
    return {};
}

void Renderer::set_scene(const Scene& scene, const std::vector<Image>& images) {
    Impl& m = *impl_;
    m.clear();
    m.materials = scene.materials;
    m.lo = glm::vec3(1e30f);
    m.hi = glm::vec3(-1e30f);
    for (const Primitive& p : scene.primitives) {
        const TextureBinding* b = nullptr;
        if (p.material >= 0 && p.material < static_cast<int>(scene.materials.size())) {
            b = &scene.materials[static_cast<std::size_t>(p.material)]
                     .channels[static_cast<int>(Channel::BaseColor)];
        }
        std::vector<float> vertices;
        vertices.reserve(p.positions.size() * 8);
        for (std::size_t v = 0; v < p.positions.size(); ++v) {
            const glm::vec3 pos = p.positions[v];
            m.lo = glm::min(m.lo, pos);
            m.hi = glm::max(m.hi, pos);
            const glm::vec3 n =
                p.normals.size() == p.positions.size() ? p.normals[v] : glm::vec3(0.0f, 1.0f, 0.0f);
            glm::vec2 uv(0.0f);
            if (b && b->image >= 0 && b->uv_set < static_cast<int>(p.uv_sets.size())) {
                uv = glm::vec2(b->uv_transform *
                               glm::vec3(p.uv_sets[static_cast<std::size_t>(b->uv_set)][v], 1.0f));
            }
            vertices.insert(vertices.end(), {pos.x, pos.y, pos.z, n.x, n.y, n.z, uv.x, uv.y});
        }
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
                     static_cast<GLsizeiptr>(p.indices.size() * sizeof(std::uint32_t)),
                     p.indices.data(), GL_STATIC_DRAW);
        const GLsizei stride = 8 * sizeof(float);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(0));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(3 * sizeof(float)));
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(6 * sizeof(float)));
        glBindVertexArray(0);
        m.meshes.push_back(mesh);
    }
    if (m.lo.x > m.hi.x) m.lo = m.hi = glm::vec3(0.0f);
    m.textures.assign(images.size(), 0);
    for (std::size_t i = 0; i < images.size(); ++i) {
        const Image& img = images[i];
        if (!validate_image(img).empty()) continue;
        GLuint tex = 0;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        const std::vector<std::uint8_t> rgba =
            to_display_rgba8(img, Rect{0, 0, img.width, img.height});
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, img.width, img.height, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, rgba.data());
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        m.textures[i] = tex;
    }
}

void Renderer::update_image(int image, const Image& pixels, const Rect& dirty) {
    Impl& m = *impl_;
    if (image < 0 || image >= static_cast<int>(m.textures.size()) ||
        !m.textures[static_cast<std::size_t>(image)])
        return;
    const Rect r = rect_intersection(dirty, Rect{0, 0, pixels.width, pixels.height});
    if (r.empty()) return;
    const std::vector<std::uint8_t> rgba = to_display_rgba8(pixels, r);
    glBindTexture(GL_TEXTURE_2D, m.textures[static_cast<std::size_t>(image)]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RGBA,
                    GL_UNSIGNED_BYTE, rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
}

void Renderer::draw(const OrbitCamera& camera, int width, int height, const ViewSettings& view) {
    Impl& m = *impl_;
    glViewport(0, 0, width, height);
    // The background is given in sRGB, and the framebuffer holds sRGB bytes (see mesh.frag).
    glClearColor(view.background.r, view.background.g, view.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(m.program);
    glUniformMatrix4fv(m.u_view_projection, 1, GL_FALSE, glm::value_ptr(camera.view_projection()));
    const glm::vec3 eye = camera.eye();
    glUniform3f(m.u_eye, eye.x, eye.y, eye.z);
    glUniform1i(m.u_lit, view.lit ? 1 : 0);
    glUniform1i(m.u_base_color, 0);
    glActiveTexture(GL_TEXTURE0);
    for (const Impl::Mesh& mesh : m.meshes) {
        const Material* mat =
            mesh.material >= 0 && mesh.material < static_cast<int>(m.materials.size())
                ? &m.materials[static_cast<std::size_t>(mesh.material)]
                : nullptr;
        const glm::vec4 factor = mat ? mat->base_color_factor : glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
        glUniform4f(m.u_base_factor, factor.r, factor.g, factor.b, factor.a);
        const TextureBinding* b =
            mat ? &mat->channels[static_cast<int>(Channel::BaseColor)] : nullptr;
        const GLuint tex = (b && b->image >= 0 && b->image < static_cast<int>(m.textures.size()))
                               ? m.textures[static_cast<std::size_t>(b->image)]
                               : 0;
        glUniform1i(m.u_has_texture, tex ? 1 : 0);
        if (tex) {
            glBindTexture(GL_TEXTURE_2D, tex);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap_of(b->wrap_s));
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap_of(b->wrap_t));
        }
        glBindVertexArray(mesh.vao);
        glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

glm::vec3 Renderer::bounds_min() const {
    return impl_->lo;
}
glm::vec3 Renderer::bounds_max() const {
    return impl_->hi;
}

Image read_framebuffer(int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    img.channels = 4;
    img.pixels.resize(static_cast<std::size_t>(width) * height * 4);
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
