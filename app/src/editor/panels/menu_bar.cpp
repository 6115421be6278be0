#include <imgui.h>

#include "editor/panels/common.h"

namespace texstitch::editor {

namespace {

// View > Background. The first is engine::ViewSettings' default (ViewOptions::background 0).
const struct {
    const char* name;
    glm::vec3 colour;  // sRGB
} kBackgrounds[] = {{"Dark grey", {0.20f, 0.21f, 0.23f}},
                    {"Mid grey", {0.45f, 0.45f, 0.46f}},
                    {"Light grey", {0.75f, 0.75f, 0.76f}},
                    {"Black", {0.0f, 0.0f, 0.0f}},
                    {"White", {1.0f, 1.0f, 1.0f}}};

void file_menu(const MenuBarState& state, Command* command) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) *command = Command::OpenFile;
    if (ImGui::MenuItem("Save", "Ctrl+S", false, state.loaded)) *command = Command::Save;
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S", false, state.loaded))
        *command = Command::SaveAs;
    ImGui::Separator();
    if (ImGui::MenuItem("Export textures...", "Ctrl+E", false, state.loaded))
        *command = Command::Export;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) *command = Command::Quit;
}

void edit_menu(const MenuBarState& state, Command* command) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, state.can_undo)) *command = Command::Undo;
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, state.can_redo)) *command = Command::Redo;
    ImGui::Separator();
    if (ImGui::MenuItem("Add stitch from image...", "Ctrl+I", false, state.loaded))
        *command = Command::AddStitch;
    if (ImGui::MenuItem("Duplicate stitch", "Ctrl+D", false, state.has_selection))
        *command = Command::DuplicateStitch;
    if (ImGui::MenuItem("Delete stitch", "Delete", false, state.has_selection))
        *command = Command::DeleteStitch;
}

bool view_menu(ViewOptions& view, const MenuBarState& state, Command* command) {
    bool changed = false;
    changed |= ImGui::MenuItem("Lit (normal maps)", "L", &view.render.lit);
    changed |= ImGui::MenuItem("Wireframe", "Z", &view.render.wireframe);
    changed |= ImGui::MenuItem("Grid", "G", &view.render.grid);
    if (ImGui::BeginMenu("Boxes")) {
        const struct {
            const char* label;
            BoxesShown boxes;
        } choices[] = {{"All", BoxesShown::All},
                       {"Selected only", BoxesShown::Selected},
                       {"None (see the result)", BoxesShown::None}};
        for (const auto& c : choices) {
            if (ImGui::MenuItem(c.label, "B", view.boxes == c.boxes)) {
                view.boxes = c.boxes;
                changed = true;
            }
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Background")) {
        int i = 0;
        for (const auto& b : kBackgrounds) {
            if (ImGui::MenuItem(b.name, nullptr, view.background == i)) {
                view.background = i;
                view.render.background = b.colour;
                changed = true;
            }
            ++i;
        }
        changed |= ImGui::ColorEdit3("Custom", &view.render.background.x);
        ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Frame model", "F", false, state.loaded)) *command = Command::FrameModel;
    return changed;
}

}  // namespace

bool menu_bar(ViewOptions& view, GizmoMode& mode, const MenuBarState& state, Command* command) {
    *command = Command::None;
    if (!ImGui::BeginMainMenuBar()) return false;
    bool changed = false;
    if (ImGui::BeginMenu("File")) {
        file_menu(state, command);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        edit_menu(state, command);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        changed |= view_menu(view, state, command);
        ImGui::EndMenu();
    }
    // The placing tools, always in sight.
    ImGui::Separator();
    const struct {
        const char* label;
        GizmoMode mode;
    } modes[] = {{"Move (W)", GizmoMode::Translate},
                 {"Rotate (E)", GizmoMode::Rotate},
                 {"Scale (R)", GizmoMode::Scale}};
    for (const auto& m : modes) {
        if (ImGui::RadioButton(m.label, mode == m.mode)) {
            mode = m.mode;
            changed = true;
        }
        ImGui::SameLine();
    }
    ImGui::Separator();
    bool follow = state.following;
    if (!state.has_selection) ImGui::BeginDisabled();
    if (ImGui::Checkbox("Follow camera (C)", &follow))
        *command = follow ? Command::StartFollow : Command::DropCube;
    if (!state.has_selection) ImGui::EndDisabled();
    ImGui::SameLine();
    changed |= ImGui::Checkbox("Keep upright", &view.keep_upright);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "Shift + drag on the model keeps the detail's up along the view's up, turned by the "
            "roll it had; off, its up is carried along the surface");
    ImGui::EndMainMenuBar();
    return changed;
}

}  // namespace texstitch::editor
