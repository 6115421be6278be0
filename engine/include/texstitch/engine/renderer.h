// texstitch engine: draws a Scene into whatever OpenGL 3.3+ core context is current (a GLFW
// window or an OSMesa buffer); it never creates one. The engine calls GL entry points directly
// (GL_GLEXT_PROTOTYPES); each executable links its provider: the editor GLVND's libOpenGL, the
// offscreen tests libOSMesa.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "texstitch/engine/camera.h"
#include "texstitch/stitch.h"

namespace texstitch::engine {

struct ViewSettings {
    bool lit = true;  // simple key + fill lighting; false shows base colour as it is
    glm::vec3 background{0.20f, 0.21f, 0.23f};  // sRGB
};

class Renderer {
  public:
    // The GL context that will draw must be current for the lifetime of the Renderer.
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Compiles the shaders. Returns "" or the compiler's message.
    std::string init();

    // Uploads the meshes and the base-colour textures (images[i] may be empty for unused images).
    void set_scene(const Scene& scene, const std::vector<Image>& images);
    // Re-uploads texels of one image (after a stitch), only inside `dirty`.
    void update_image(int image, const Image& pixels, const Rect& dirty);

    // Draws into the current framebuffer's [0, width) x [0, height).
    void draw(const OrbitCamera& camera, int width, int height, const ViewSettings& view);

    // The scene-space bounds of what set_scene uploaded.
    glm::vec3 bounds_min() const;
    glm::vec3 bounds_max() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The current framebuffer's pixels as RGBA8, row 0 at the top.
Image read_framebuffer(int width, int height);

// An image as sRGB-encoded RGBA8 for display (grey and grey+alpha expanded, 16-bit and float
// converted, linear data encoded), limited to `rect`.
std::vector<std::uint8_t> to_display_rgba8(const Image& image, const Rect& rect);

}  // namespace texstitch::engine
