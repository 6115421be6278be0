// texstitch editor: what the panels and the keyboard ask of the editor. A Command is an action
// that a menu item, a panel's button and a shortcut share (Editor::run carries it out); a Gesture
// is what an edit of the project is part of (Editor::commit files it), so that all the edits of
// one gesture make one undo step.
#pragma once

#include <cstdint>

namespace texstitch::editor {

enum class Command {
    None,
    OpenFile,  // the file dialog, for a model or a project
    Save,      // under the project's own path; asks for one (Save As) when it has none
    SaveAs,
    Export,  // the folder dialog, for the baked textures
    Quit,    // asks about unsaved changes first
    Undo,
    Redo,
    AddStitch,   // the file dialog, for the image of a new stitch
    AddMap,      // the file dialog, for a further map of the selected stitch
    ChooseMask,  // the file dialog, for the selected stitch's mask
    ReplaceDetail,  // the file dialog, for another image as the selected stitch's own detail
    DuplicateStitch,
    DeleteStitch,
    MoveStitchUp,  // up the stack: drawn over more
    MoveStitchDown,
    FrameModel,
    StartFollow,   // camera-follow for the selected stitch
    DropCube,      // ends camera-follow, keeping the cube where it is
    CancelFollow,  // ends camera-follow, putting the cube back
};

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
