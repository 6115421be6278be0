// texstitch engine: draws a Scene into whatever OpenGL 3.3+ core context is current (a GLFW
// window, an EGL pbuffer or an OSMesa buffer); it never creates one. The engine calls GL entry
// points directly (GL_GLEXT_PROTOTYPES); each executable links its provider: the editor GLVND's
// libOpenGL, the offscreen tests libOSMesa.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "texstitch/engine/camera.h"
#include "texstitch/stitch.h"

namespace texstitch::engine {

struct ViewSettings {
    bool lit = true;  // simple key + fill lighting with normal maps; false shows base colour as is
    glm::vec3 background{0.20f, 0.21f, 0.23f};  // sRGB
    bool wireframe = false;                     // triangle edges over the shaded model
    bool grid = false;                          // a ground grid under the model
};

// A rectangle of the current framebuffer in GL pixels (origin bottom-left).
struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;
};

// A texture cube to draw: a translucent box, the detail on its front face (+Z), and an arrow
// along -Z, the direction it projects in.
struct BoxOverlay {
    Box box;
    int detail = -1;  // from add_detail, or -1
    bool selected = false;
    // A wrap stitch: where its detail lands on the surface (Stitcher::wrap_outline), scene-space
    // segments of two points each, drawn over the model in the box's edge colour.
    std::vector<glm::vec3> outline;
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

    // Uploads the meshes and the textures the materials sample (images[i] may be empty for
    // unused images). Images sampled by a data channel (normal, metallic-roughness, occlusion)
    // are uploaded as raw values, colour images as sRGB.
    void set_scene(const Scene& scene, const std::vector<Image>& images);
    // Re-uploads texels of one image (after a stitch), only inside `dirty`, then its mipmaps.
    void update_image(int image, const Image& pixels, const Rect& dirty);
    void update_image(int image, const Image& pixels, const std::vector<Rect>& dirty);
    // Drafts: while one is set, image `image` is drawn (in the viewport and the texture view)
    // from `draft`, a reduced copy, uploaded whole the first time and then only inside `dirty`
    // (rects of the draft). clear_drafts() shows the images' own textures again.
    void update_draft(int image, const Image& draft, const std::vector<Rect>& dirty);
    void clear_drafts();
    bool has_draft(int image) const;
    // The GL texture name of an image (0 if not uploaded; never its draft).
    unsigned texture_of(int image) const;
    bool is_data_image(int image) const;

    // Detail images shown on the cubes' front faces. Returns an id for BoxOverlay::detail.
    int add_detail(const Image& detail);
    void remove_detail(int id);

    // Faces drawn tinted over the model (a warning's faces); empty clears.
    void set_highlight(const std::vector<FaceRef>& faces);

    // Clears the viewport to the background and draws the model, the grid and the wireframe
    // (as `view` says), the highlighted faces, then the boxes.
    void draw(const OrbitCamera& camera, const Viewport& viewport, const ViewSettings& view,
              const std::vector<BoxOverlay>& boxes = {});
    // Draws into the current framebuffer's [0, width) x [0, height).
    void draw(const OrbitCamera& camera, int width, int height, const ViewSettings& view);

    // Renders the texture view: `image` over uv [uv_min, uv_max] (a zoomed region), with the UV
    // wireframe of every triangle that samples it, into an offscreen width x height RGBA8
    // texture of sRGB bytes whose row 0 is uv_min.y (the top, as the UI shows it). Returns the
    // texture's GL name (owned by the renderer, reused by the next call), or 0.
    unsigned render_texture_view(int image, glm::vec2 uv_min, glm::vec2 uv_max, int width,
                                 int height, bool wireframe);

    // The scene-space bounds of what set_scene uploaded.
    glm::vec3 bounds_min() const;
    glm::vec3 bounds_max() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The current framebuffer's pixels as RGBA8, row 0 at the top.
Image read_framebuffer(int width, int height);
// A texture's level 0 as RGBA8, row 0 being the texture's first row.
Image read_texture(unsigned texture, int width, int height);

// An image as RGBA8 for display, limited to `rect`: grey and grey+alpha expanded, 16-bit and
// float converted. Colour images come out sRGB-encoded (linear ones encoded); with as_data the
// values are kept as they are (normal maps and other data).
std::vector<std::uint8_t> to_display_rgba8(const Image& image, const Rect& rect,
                                           bool as_data = false);
// The same into a caller's buffer (grown when too small; the first rect's bytes come first).
void to_display_rgba8(const Image& image, const Rect& rect, bool as_data,
                      std::vector<std::uint8_t>* out);

}  // namespace texstitch::engine
