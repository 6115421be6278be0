#include <imgui.h>

#include "editor/panels/common.h"

namespace texstitch::editor {

void log_panel(const PanelRect& where, const std::vector<LogEntry>& log, bool* scroll_to_end) {
    place(where);
    ImGui::Begin("Log", nullptr, kPanelFlags);
    for (const LogEntry& e : log) {
        const ImVec4 c = e.level == LogEntry::Level::Error     ? kErrorText
                         : e.level == LogEntry::Level::Warning ? ImVec4(1.0f, 0.8f, 0.35f, 1.0f)
                                                               : ImVec4(0.8f, 0.8f, 0.8f, 1.0f);
        ImGui::PushStyleColor(ImGuiCol_Text, c);
        ImGui::TextWrapped("%s", e.text.c_str());
        ImGui::PopStyleColor();
    }
    if (*scroll_to_end) {
        ImGui::SetScrollHereY(1.0f);
        *scroll_to_end = false;
    }
    ImGui::End();
}

}  // namespace texstitch::editor
