// texstitch editor: what the viewport shows besides the model.
#pragma once

namespace texstitch::editor {

// Which texture cubes the viewport draws: all, only the selected one, or none (to look at the
// result alone). B cycles through them in this order.
enum class BoxesShown { All, Selected, None };

}  // namespace texstitch::editor
