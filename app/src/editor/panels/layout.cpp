#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "editor/panels/common.h"

namespace texstitch::editor {

Layout compute_layout() {
    const ImGuiIO& io = ImGui::GetIO();
    const float width = io.DisplaySize.x, height = io.DisplaySize.y;
    float menu = ImGui::GetFrameHeight();
    float status = ImGui::GetFrameHeight() + 4.0f;
    float left = std::clamp(width * 0.22f, 250.0f, 360.0f);
    float right = std::clamp(width * 0.24f, 260.0f, 420.0f);
    if (left + right > width * 0.7f) {
        const float s = width * 0.7f / (left + right);
        left *= s;
        right *= s;
    }
    menu = std::floor(menu);
    status = std::floor(status);
    left = std::floor(left);
    right = std::floor(right);

    Layout l;
    const float avail = height - menu - status;
    const float layers_height = std::floor(avail * 0.34f);
    l.layers = {0.0f, menu, left, layers_height};
    const float stitch_top = menu + layers_height;
    l.stitch = {0.0f, stitch_top, left, height - status - stitch_top};
    const float texture_height = std::floor(avail * 0.5f);
    const float warnings_height = std::floor(avail * 0.25f);
    l.texture = {width - right, menu, right, texture_height};
    l.warnings = {width - right, menu + texture_height, right, warnings_height};
    const float log_top = menu + texture_height + warnings_height;
    l.log = {width - right, log_top, right, height - status - log_top};
    l.status = {0.0f, height - status, width, status};
    l.viewport = {left, menu,
                  static_cast<float>(std::max(1, static_cast<int>(width - right - left))),
                  static_cast<float>(std::max(1, static_cast<int>(height - status - menu)))};
    return l;
}

}  // namespace texstitch::editor
