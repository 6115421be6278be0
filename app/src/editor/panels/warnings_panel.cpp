#include <imgui.h>

#include <string>

#include "editor/panels/common.h"

namespace texstitch::editor {

namespace {

// A selectable as tall as the wrapped message, with the message drawn over it.
bool wrapped_selectable(const std::string& text, bool chosen) {
    const float wrap = ImGui::GetContentRegionAvail().x;
    const ImVec2 ts = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const bool clicked = ImGui::Selectable("##warning", chosen, 0, ImVec2(0, ts.y));
    ImGui::GetWindowDrawList()->AddText(nullptr, 0.0f, at, kWarningText, text.c_str(), nullptr,
                                        wrap);
    return clicked;
}

}  // namespace

bool warnings_panel(const PanelRect& where, const Document& doc, WarningsPanelState& ui,
                    WarningPick* pick) {
    *pick = WarningPick{};
    place(where);
    const StackReport& report = doc.report();
    std::size_t count = doc.stitch_errors().size();
    for (const StitchReport& r : report.stitches) count += r.warnings.size();
    const std::string title = "Warnings (" + std::to_string(count) + ")###Warnings";
    ImGui::Begin(title.c_str(), nullptr, kPanelFlags);
    bool changed = false;
    if (doc.loaded()) {
        changed |= ImGui::Checkbox("Highlight affected faces", &ui.highlight);
        const io::Project& p = doc.project();
        ImGui::PushID("errors");
        for (const auto& [i, e] : doc.stitch_errors()) {
            if (i < 0 || static_cast<std::size_t>(i) >= p.stitches.size()) continue;
            ImGui::PushID(i);
            ImGui::PushStyleColor(ImGuiCol_Text, kErrorText);
            const std::string label = p.stitches[static_cast<std::size_t>(i)].name + ": " + e;
            if (ImGui::Selectable(label.c_str(), false)) {
                pick->stitch = i;
                pick->error = true;
            }
            ImGui::PopStyleColor();
            ImGui::PopID();
        }
        ImGui::PopID();
        const std::vector<int>& owners = doc.report_stitches();
        for (std::size_t r = 0; r < report.stitches.size(); ++r) {
            // A report made before an undo or a delete may name a stitch that is gone: it is
            // replaced by the next stitch; until then its warnings are not shown.
            if (r >= owners.size() || owners[r] < 0 ||
                static_cast<std::size_t>(owners[r]) >= p.stitches.size())
                continue;
            const std::vector<Warning>& ws = report.stitches[r].warnings;
            ImGui::PushID(static_cast<int>(r));
            for (std::size_t w = 0; w < ws.size(); ++w) {
                ImGui::PushID(static_cast<int>(w));
                const int owner = owners[r];
                const std::string label =
                    p.stitches[static_cast<std::size_t>(owner)].name + ": " + ws[w].message;
                const WarningRef ref{static_cast<int>(r), static_cast<int>(w)};
                const bool chosen =
                    ui.chosen.report == ref.report && ui.chosen.warning == ref.warning;
                if (wrapped_selectable(label, chosen)) {
                    ui.chosen = ref;
                    changed = true;
                    pick->stitch = owner;
                    pick->error = false;
                    if (ws[w].face_count > 0) pick->look_at = ws[w].where;  // look there
                }
                ImGui::PopID();
            }
            ImGui::PopID();
        }
        if (count == 0) ImGui::TextDisabled("No warnings.");
    }
    ImGui::End();
    return changed;
}

}  // namespace texstitch::editor
