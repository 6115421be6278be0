// texstitch editor: what the viewport shows besides the model, as plain state that the View menu
// and the shortcuts edit and the renderer is given each frame.
#pragma once

#include "texstitch/engine/renderer.h"

namespace texstitch::editor {

// Which texture cubes the viewport draws: all, only the selected one, or none (to look at the
// result alone). B cycles through them in this order.
enum class BoxesShown { All, Selected, None };

struct ViewOptions {
    engine::ViewSettings render;  // lighting, wireframe, grid, background colour
    BoxesShown boxes = BoxesShown::All;
    // The View > Background entry last chosen (an index into the menu's list, whose first entry
    // is engine::ViewSettings' default colour). Custom edits render.background and leaves it.
    int background = 0;
    // Surface drag keeps the detail upright: its up along the view's up projected onto the
    // surface, turned by the roll it had when the drag began (else its up is carried along the
    // surface from point to point, and a loop comes back rolled).
    bool keep_upright = true;
};

}  // namespace texstitch::editor
