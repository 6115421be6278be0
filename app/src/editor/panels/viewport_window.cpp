#include <imgui.h>

#include <cmath>
#include <string>

#include "editor/keys.h"
#include "editor/panels/common.h"

namespace texstitch::editor {

namespace {

ImU32 axis_colour(int axis, bool hot) {
    if (hot) return IM_COL32(255, 220, 60, 255);
    const ImU32 c[3] = {IM_COL32(235, 70, 70, 255), IM_COL32(90, 210, 90, 255),
                        IM_COL32(80, 140, 255, 255)};
    return c[axis];
}

// A plain click: the stitch whose box the cursor's ray enters first (before the model's surface
// hides it) is selected; the others along the ray wait for Tab.
void select_under(const ViewportInput& in, const GizmoView& view, glm::vec2 mouse,
                  ViewportState& ui, ViewportEdit* edit) {
    const Ray ray = ray_through_pixel(view.camera, mouse.x, mouse.y, view.width, view.height);
    const auto surface = pick_surface(in.doc->scene(), ray);
    const auto& stitches = in.doc->project().stitches;
    std::vector<std::optional<Box>> boxes(stitches.size());
    for (std::size_t i = 0; i < stitches.size(); ++i)
        if (stitches[i].visible || static_cast<int>(i) == in.selected) boxes[i] = stitches[i].box;
    ui.picked = boxes_along_ray(ray, boxes, surface ? std::optional<float>(surface->distance)
                                                    : std::nullopt);
    ui.pick = 0;
    if (!ui.picked.empty()) {
        edit->select = ui.picked[0];
        edit->candidates = static_cast<int>(ui.picked.size());
    } else if (surface && in.selected >= 0) {
        edit->place_hint = true;
    }
}

// A press in the viewport while no drag is going on: starts one (ui.drag), or asks to drop the
// cube when camera-follow is on. `box` is the selected stitch's, or nullptr.
void start_drag(const ViewportInput& in, const GizmoView& view, glm::vec2 mouse, const Box* box,
                ViewportState& ui, bool* following, ViewportEdit* edit) {
    const ImGuiIO& io = ImGui::GetIO();
    ui.hot = box && !*following ? gizmo_hit(in.mode, *box, view, mouse) : GizmoHandle::None;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
        ui.drag =
            (io.KeyShift || io.KeyAlt) ? ViewportState::Drag::Pan : ViewportState::Drag::Orbit;
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) && io.KeyAlt) {
        ui.drag = ViewportState::Drag::Dolly;
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        if (io.KeyAlt) {
            ui.drag = ViewportState::Drag::Orbit;
        } else if (*following) {
            edit->drop_cube = true;
            *following = false;
        } else if (box && ui.hot != GizmoHandle::None) {
            ui.gizmo.emplace(in.mode, ui.hot, *box, view, mouse, in.keep_aspect);
            ui.drag = ViewportState::Drag::Gizmo;
            edit->new_gesture = true;
        } else if (box && io.KeyShift) {
            ui.drag = ViewportState::Drag::Surface;
            edit->new_gesture = true;
        } else {
            select_under(in, view, mouse, ui, edit);
        }
    }
    ui.last_mouse = mouse;
}

// One frame of the drag in ui.drag: the camera turns, pans or dollies, or *box follows the
// handle or the surface under the cursor. Returns true when it changed *box (edit->gesture).
bool continue_drag(const ViewportInput& in, glm::vec2 mouse, int width, int height,
                   ViewportState& ui, engine::OrbitCamera& camera, Box* box, ViewportEdit* edit) {
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 delta = mouse - ui.last_mouse;
    const float vh = static_cast<float>(height);
    // The gesture the box's edits belong to so far: none when this frame began a drag.
    const Gesture active = edit->new_gesture ? Gesture::None : in.active;
    bool changed = false;
    switch (ui.drag) {
        case ViewportState::Drag::Orbit:
            camera.orbit(-delta.x * 0.008f, delta.y * 0.008f);
            break;
        case ViewportState::Drag::Pan:
            camera.pan(-delta.x / vh, delta.y / vh);
            break;
        case ViewportState::Drag::Dolly:
            camera.zoom(std::pow(1.01f, -delta.x - delta.y));
            break;
        case ViewportState::Drag::Gizmo:
            if (box && ui.gizmo) {
                const Box next = ui.gizmo->update(mouse);
                if (next != *box) {
                    *box = next;
                    edit->gesture = Gesture::HandleDrag;
                    changed = true;
                }
            }
            break;
        case ViewportState::Drag::Surface:
            // Placed on the first frame the cursor is over the model, then whenever it moves.
            if (box && (delta != glm::vec2(0.0f) || active == Gesture::None)) {
                const GizmoView now = gizmo_view(camera, width, height);
                if (const auto hit = pick_surface(in.doc->scene(), now, mouse)) {
                    *box = place_on_surface(*box, *hit);
                    edit->gesture = Gesture::SurfaceDrag;
                    changed = true;
                }
            }
            break;
        case ViewportState::Drag::None:
            break;
    }
    ui.last_mouse = mouse;
    if (!(io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2])) {
        ui.drag = ViewportState::Drag::None;
        ui.gizmo.reset();
    }
    return changed;
}

// The box's handles, where gizmo_geometry puts them (and gizmo_hit finds them), `lit` in yellow.
void draw_gizmo(ImDrawList* draw, ImVec2 origin, GizmoMode mode, const Box& box,
                const GizmoView& view, GizmoHandle lit) {
    const auto g = gizmo_geometry(mode, box, view);
    if (!g) return;
    auto P = [&](glm::vec2 p) { return ImVec2(origin.x + p.x, origin.y + p.y); };
    for (int a = 0; a < 3; ++a) {
        const bool hot = lit == axis_handle(a);
        const ImU32 c = axis_colour(a, hot);
        if (mode == GizmoMode::Rotate) {
            const std::vector<glm::vec2>& ring = g->rings[static_cast<std::size_t>(a)];
            for (std::size_t k = 1; k < ring.size(); ++k)
                draw->AddLine(P(ring[k - 1]), P(ring[k]), c, hot ? 3.0f : 2.0f);
        } else if (g->visible[static_cast<std::size_t>(a)]) {
            const glm::vec2 e = g->ends[static_cast<std::size_t>(a)];
            draw->AddLine(P(g->centre), P(e), c, hot ? 3.5f : 2.5f);
            if (mode == GizmoMode::Translate) {
                const glm::vec2 dir = glm::normalize(e - g->centre + glm::vec2(1e-6f));
                const glm::vec2 n(-dir.y, dir.x);
                draw->AddTriangleFilled(P(e + dir * 12.0f), P(e + n * 5.0f), P(e - n * 5.0f), c);
            } else {
                draw->AddRectFilled(P(e - glm::vec2(5.0f)), P(e + glm::vec2(5.0f)), c);
            }
            const char* names[3] = {"X", "Y", "Z"};
            draw->AddText(P(e + glm::vec2(8.0f, -8.0f)), c, names[a]);
        }
    }
    if (mode != GizmoMode::Rotate) {
        const bool hot = lit == GizmoHandle::Centre;
        draw->AddCircleFilled(P(g->centre), 6.0f,
                              hot ? IM_COL32(255, 220, 60, 255) : IM_COL32(230, 230, 230, 220));
    }
}

// Lines of text down the viewport's top-left corner, each on a dark plate, wrapped to its width.
class Notes {
  public:
    Notes(ImDrawList* draw, ImVec2 origin, float width)
        : draw_(draw), x_(origin.x + 10.0f), y_(origin.y + 8.0f), wrap_(width - 20.0f) {}
    void line(ImU32 colour, const std::string& text) {
        const ImVec2 ts = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap_);
        draw_->AddRectFilled(ImVec2(x_ - 4, y_ - 2), ImVec2(x_ + ts.x + 4, y_ + ts.y + 2),
                             IM_COL32(20, 20, 22, 190), 3.0f);
        draw_->AddText(nullptr, 0.0f, ImVec2(x_, y_), colour, text.c_str(), nullptr, wrap_);
        y_ += ts.y + 6.0f;
    }

  private:
    ImDrawList* draw_;
    float x_, y_, wrap_;
};

// Camera-follow's hint, and the selected stitch's error and warnings, where the artist looks.
void draw_notes(ImDrawList* draw, ImVec2 origin, float width, bool following, const Document& doc,
                int selected) {
    Notes notes(draw, origin, width);
    if (following)
        notes.line(IM_COL32(120, 200, 255, 255),
                   "Camera-follow: orbit to aim, click / C / Enter to drop, Esc to cancel");
    if (selected < 0) return;
    const auto err = doc.stitch_errors().find(selected);
    if (err != doc.stitch_errors().end())
        notes.line(IM_COL32(255, 115, 100, 255), "Not applied: " + err->second);
    if (const StitchReport* r = doc.report_of(selected))
        for (const Warning& w : r->warnings) notes.line(kWarningText, "! " + w.message);
}

}  // namespace

bool viewport_window(const PanelRect& where, const ViewportInput& in, ViewportState& ui,
                     engine::OrbitCamera& camera, Box* box, ViewportEdit* edit) {
    *edit = ViewportEdit{};
    place(where);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("##viewport", nullptr,
                 kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBackground |
                     ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    ImGui::PopStyleVar();
    const ImVec2 origin(where.x, where.y);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    ImGui::SetCursorScreenPos(origin);
    ImGui::InvisibleButton("##view", ImVec2(where.width, where.height),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle |
                               ImGuiButtonFlags_MouseButtonRight);
    const bool hovered = ImGui::IsItemHovered();
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse(io.MousePos.x - origin.x, io.MousePos.y - origin.y);
    if (!in.doc->loaded()) {
        const char* hint =
            "Drop a model (.gltf, .glb, .obj) or a project (.json) here,\nor use "
            "File > Open.";
        const ImVec2 ts = ImGui::CalcTextSize(hint);
        draw->AddText(
            ImVec2(origin.x + (where.width - ts.x) * 0.5f, origin.y + (where.height - ts.y) * 0.5f),
            IM_COL32(200, 200, 200, 255), hint);
        ImGui::End();
        return false;
    }
    const int width = static_cast<int>(where.width), height = static_cast<int>(where.height);
    // The view the handles are hit and drawn in: the camera as the frame found it.
    const GizmoView view = gizmo_view(camera, width, height);
    bool following = in.following;  // off from the click that drops the cube
    bool changed = false;
    if (hovered && io.MouseWheel != 0.0f) camera.zoom(std::pow(0.9f, io.MouseWheel));
    if (hovered && ui.drag == ViewportState::Drag::None)
        start_drag(in, view, mouse, box, ui, &following, edit);
    // Tab: the next box along the last selecting click's ray.
    const int count = static_cast<int>(in.doc->project().stitches.size());
    if (!io.WantTextInput && ui.picked.size() > 1 && ui.drag == ViewportState::Drag::None &&
        ImGui::IsKeyPressed(kKeyTab, false)) {
        ui.pick = (ui.pick + 1) % ui.picked.size();
        if (ui.picked[ui.pick] < count) {
            edit->select = ui.picked[ui.pick];
            edit->candidates = static_cast<int>(ui.picked.size());
        }
    }
    if (ui.drag != ViewportState::Drag::None)
        changed = continue_drag(in, mouse, width, height, ui, camera, box, edit);
    if (box && !following)
        draw_gizmo(draw, origin, in.mode, *box, view, ui.gizmo ? ui.gizmo->handle() : ui.hot);
    draw_notes(draw, origin, where.width, following, *in.doc, in.selected);
    ImGui::End();
    return changed;
}

}  // namespace texstitch::editor
