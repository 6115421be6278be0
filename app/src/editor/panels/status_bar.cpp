#include <imgui.h>

#include <cstdio>

#include "editor/panels/common.h"

namespace texstitch::editor {

void status_bar(const PanelRect& where, const LogEntry& status, const Document& doc,
                const FrameStats& stats) {
    place(where);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
    ImGui::Begin("##status", nullptr,
                 kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    std::string right;
    if (doc.loaded()) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "%s triangles  |  %zu stitches  |  stitch %.1f ms  |  "
                      "frame %.1f ms",
                      with_commas(doc.stitcher().triangle_count()).c_str(),
                      doc.project().stitches.size(), doc.last_stitch_ms(), stats.frame_ms);
        right = buf;
    }
    const float rw = ImGui::CalcTextSize(right.c_str()).x;
    const bool is_error = status.level == LogEntry::Level::Error;
    ImGui::PushClipRect(ImGui::GetCursorScreenPos(),
                        ImVec2(ImGui::GetCursorScreenPos().x + where.width - rw - 40.0f,
                               ImGui::GetCursorScreenPos().y + where.height),
                        true);
    if (is_error) ImGui::PushStyleColor(ImGuiCol_Text, kErrorText);
    ImGui::TextUnformatted(status.text.empty() ? "Ready" : status.text.c_str());
    if (is_error) ImGui::PopStyleColor();
    ImGui::PopClipRect();
    ImGui::SameLine(where.width - rw - 16.0f);
    ImGui::TextDisabled("%s", right.c_str());
    ImGui::End();
    ImGui::PopStyleVar();
}

}  // namespace texstitch::editor
