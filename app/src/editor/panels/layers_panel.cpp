#include <imgui.h>

#include <string>

#include "editor/panels/common.h"

namespace texstitch::editor {

namespace {

// "back mark   [baseColor + roughness]": the stitch and every channel it lands in.
std::string layer_label(const io::ProjectStitch& s) {
    std::string channels = channel_name(s.options.target);
    for (const io::ProjectMap& m : s.maps) channels += std::string(" + ") + map_kind_name(m.kind);
    return s.name + "   [" + channels + "]";
}

void stack_buttons(bool has_selection, Command* command) {
    if (ImGui::Button("Add...")) *command = Command::AddStitch;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A new stitch from an image file (Ctrl+I)");
    ImGui::SameLine();
    if (!has_selection) ImGui::BeginDisabled();
    if (ImGui::Button("Duplicate")) *command = Command::DuplicateStitch;
    ImGui::SameLine();
    if (ImGui::Button("Delete")) *command = Command::DeleteStitch;
    ImGui::SameLine();
    if (ImGui::ArrowButton("##up", ImGuiDir_Up)) *command = Command::MoveStitchUp;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Move up the stack (drawn over more)");
    ImGui::SameLine();
    if (ImGui::ArrowButton("##down", ImGuiDir_Down)) *command = Command::MoveStitchDown;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Move down the stack");
    if (!has_selection) ImGui::EndDisabled();
}

}  // namespace

bool layers_panel(const PanelRect& where, const Document& doc, int selected, int* clicked,
                  int* toggled, Command* command) {
    *command = Command::None;
    *clicked = *toggled = -1;
    place(where);
    ImGui::Begin("Layers", nullptr, kPanelFlags);
    if (!doc.loaded()) {
        ImGui::TextWrapped("Open a model or project (File > Open, or drop it on the window).");
        ImGui::End();
        return false;
    }
    bool changed = false;
    const io::Project& project = doc.project();
    stack_buttons(selected >= 0, command);
    ImGui::TextDisabled("Top of the stack first");
    ImGui::BeginChild("##layers", ImVec2(0, 0), true);
    const std::map<int, std::string>& errors = doc.stitch_errors();
    for (int i = static_cast<int>(project.stitches.size()) - 1; i >= 0; --i) {
        const io::ProjectStitch& s = project.stitches[static_cast<std::size_t>(i)];
        ImGui::PushID(i);
        bool visible = s.visible;
        if (ImGui::Checkbox("##visible", &visible)) {
            *toggled = i;
            changed = true;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip(visible ? "Hide" : "Show");
        ImGui::SameLine();
        const bool bad = errors.count(i) != 0;
        if (bad) ImGui::PushStyleColor(ImGuiCol_Text, kErrorText);
        if (!s.visible) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.55f, 0.55f, 0.55f, 1.0f));
        if (ImGui::Selectable(layer_label(s).c_str(), selected == i)) {
            *clicked = selected = i;
            changed = true;
        }
        if (!s.visible) ImGui::PopStyleColor();
        if (bad) ImGui::PopStyleColor();
        if (bad && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", errors.at(i).c_str());
        ImGui::PopID();
    }
    if (project.stitches.empty())
        ImGui::TextWrapped(
            "No stitches yet. Add one from an image, or drop an image on the "
            "viewport.");
    ImGui::EndChild();
    ImGui::End();
    return changed;
}

}  // namespace texstitch::editor
