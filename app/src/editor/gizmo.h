// texstitch editor: the texture cube's gizmo handles (translate, rotate, scale), GL-free. The
// handles follow the box's own axes (X detail right, Y detail up, Z out of the front face), as
// a decal projector is aimed. Their screen geometry is shared by drawing and hit testing, so a
// handle is grabbed exactly where it is drawn.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "editor/placement.h"
#include "texstitch/engine/camera.h"
#include "texstitch/types.h"

namespace texstitch::editor {

enum class GizmoMode { Translate, Rotate, Scale };
// Axis handles, and the centre handle: free move in the view plane, or uniform scale.
enum class GizmoHandle { None, X, Y, Z, Centre };

// The handle of box axis 0 (X), 1 (Y) or 2 (Z), and the axis of an axis handle.
constexpr GizmoHandle axis_handle(int axis) {
    return axis == 0 ? GizmoHandle::X : axis == 1 ? GizmoHandle::Y : GizmoHandle::Z;
}
constexpr int handle_axis(GizmoHandle handle) {
    return handle == GizmoHandle::X ? 0 : handle == GizmoHandle::Y ? 1 : 2;
}

// The viewport the gizmo lives in: pixels, y down, origin at the viewport's top-left.
struct GizmoView {
    engine::OrbitCamera camera;
    int width = 1, height = 1;
};

// `camera` seen in a viewport of width x height pixels (each at least 1), its aspect set to match.
GizmoView gizmo_view(const engine::OrbitCamera& camera, int width, int height);

// The model's surface under viewport pixel `px` (y down), if any.
std::optional<SurfaceHit> pick_surface(const Scene& scene, const GizmoView& view, glm::vec2 px);

// A scene point in viewport pixels; nullopt when it is behind the camera.
std::optional<glm::vec2> to_screen(const GizmoView& view, const glm::vec3& point);

inline constexpr float kGizmoPixels = 90.0f;  // handle length on screen
inline constexpr float kGizmoGrabPixels = 7.0f;

struct GizmoGeometry {
    glm::vec2 centre{0.0f};
    // Per axis: for translate and scale the handle's end on screen; for rotate the ring.
    std::array<glm::vec2, 3> ends{};
    std::array<std::vector<glm::vec2>, 3> rings;
    std::array<bool, 3> visible{{true, true, true}};  // axis not pointing into the screen
    std::array<glm::vec3, 3> axes{};                  // unit, scene space
    float world_length = 1.0f;                        // scene length of a handle
};

std::optional<GizmoGeometry> gizmo_geometry(GizmoMode mode, const Box& box, const GizmoView& view);

// The handle under the cursor (viewport pixels), or None.
GizmoHandle gizmo_hit(GizmoMode mode, const Box& box, const GizmoView& view, glm::vec2 mouse);

// One drag of a handle: the box follows the cursor from where the drag began. The uniform scale
// (the centre dot in scale mode) multiplies the size by 2^((dx - dy) / kGizmoPixels) for a drag
// of (dx, dy) pixels (y down): right or up grows, a handle's length doubles it.
class GizmoDrag {
  public:
    GizmoDrag(GizmoMode mode, GizmoHandle handle, const Box& box, const GizmoView& view,
              glm::vec2 mouse, bool keep_aspect);
    Box update(glm::vec2 mouse) const;
    GizmoHandle handle() const { return handle_; }
    GizmoMode mode() const { return mode_; }

  private:
    // Where the cursor's ray comes closest to the drag axis, as a distance along it from the
    // box's centre; nullopt when the ray runs along the axis.
    std::optional<float> axis_param(glm::vec2 mouse) const;
    std::optional<glm::vec3> plane_point(glm::vec2 mouse, const glm::vec3& normal) const;

    GizmoMode mode_;
    GizmoHandle handle_;
    Box start_;
    GizmoView view_;
    glm::vec2 mouse0_;
    glm::vec3 axis_{0.0f};
    bool keep_aspect_;
    float t0_ = 0.0f;
    bool t0_ok_ = false;
    glm::vec3 p0_{0.0f};
    bool p0_ok_ = false;
};

}  // namespace texstitch::editor
