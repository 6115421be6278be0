// texstitch editor: what the panels' files share (not the editor's API: see panels.h).
#pragma once

#include <imgui.h>

#include <cstddef>
#include <string>

#include "editor/panels/panels.h"

namespace texstitch::editor {

// Every side panel: fixed in place, its size set by the layout, never saved.
constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

// Text colours: an error (a stitch that cannot be applied, a file that will not read), and a
// stitch's warning where the warnings are listed and in the viewport.
inline const ImVec4 kErrorText(1.0f, 0.45f, 0.4f, 1.0f);
constexpr ImU32 kWarningText = IM_COL32(255, 205, 90, 255);

// The next window's position and size.
inline void place(const PanelRect& r) {
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
    ImGui::SetNextWindowSize(ImVec2(r.width, r.height));
}

// 4672 -> "4,672".
std::string with_commas(std::size_t n);

}  // namespace texstitch::editor
