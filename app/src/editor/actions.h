// texstitch editor: what an edit of the project is part of. Editor::commit files each edit under
// its Gesture, so that all the edits of one gesture make one undo step.
#pragma once

#include <cstdint>

namespace texstitch::editor {

// Successive edits of the same gesture amend one undo step; an edit of another gesture, or of
// Gesture::None, starts a new one. The values below 2^32 are widgets: widget_gesture(id) is the
// gesture of dragging or typing in the Dear ImGui item `id` (one slider drag, one field typed).
enum class Gesture : std::uint64_t {
    None = 0,                   // a step of its own: a button, a checkbox, a menu item, a key
    HandleDrag = 1ull << 32,    // dragging a gizmo handle
    SurfaceDrag = 2ull << 32,   // dragging the box over the model's surface
    CameraFollow = 3ull << 32,  // the cube riding with the camera, from C until it is dropped
};

constexpr Gesture widget_gesture(std::uint32_t imgui_item_id) {
    return static_cast<Gesture>(imgui_item_id);
}

}  // namespace texstitch::editor
