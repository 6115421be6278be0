#include <imgui.h>

#include "editor/panels/common.h"

namespace texstitch::editor {

namespace {

// The next window centred in the main window when it appears.
void centre_next_window() {
    const ImGuiViewport* v = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(v->Pos.x + v->Size.x * 0.5f, v->Pos.y + v->Size.y * 0.5f),
                            ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
}

bool escape_pressed() {
    return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
}

}  // namespace

RecoverAnswer recover_modal(bool offered, const std::string& title, const std::string& when,
                            std::size_t stitches) {
    constexpr const char* kTitle = "Recover unsaved work?";
    if (offered && !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId))
        ImGui::OpenPopup(kTitle);
    centre_next_window();
    RecoverAnswer answer = RecoverAnswer::None;
    if (ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::PushTextWrapPos(520.0f);
        ImGui::Text("texstitch did not close cleanly while %s had unsaved changes.", title.c_str());
        ImGui::Text("The work autosaved at %s (%zu stitches) can be recovered.", when.c_str(),
                    stitches);
        ImGui::PopTextWrapPos();
        ImGui::Spacing();
        if (ImGui::Button("Recover", ImVec2(120, 0))) {
            ImGui::CloseCurrentPopup();
            answer = RecoverAnswer::Recover;
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard", ImVec2(120, 0))) {
            ImGui::CloseCurrentPopup();
            answer = RecoverAnswer::Discard;
        }
        ImGui::EndPopup();
    }
    return answer;
}

UnsavedAnswer unsaved_changes_modal(bool* ask, const std::string& title) {
    constexpr const char* kTitle = "Unsaved changes";
    if (*ask) {
        ImGui::OpenPopup(kTitle);
        *ask = false;
    }
    centre_next_window();
    UnsavedAnswer answer = UnsavedAnswer::None;
    if (ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("Save the changes to %s first?", title.c_str());
        ImGui::Spacing();
        if (ImGui::Button("Save", ImVec2(120, 0))) {
            ImGui::CloseCurrentPopup();
            answer = UnsavedAnswer::Save;
        }
        ImGui::SameLine();
        if (ImGui::Button("Don't save", ImVec2(120, 0))) {
            ImGui::CloseCurrentPopup();
            answer = UnsavedAnswer::DontSave;
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(120, 0)) || escape_pressed()) {
            ImGui::CloseCurrentPopup();
            answer = UnsavedAnswer::Cancel;
        }
        ImGui::EndPopup();
    }
    return answer;
}

SourceDirAnswer source_dir_modal(bool* ask, const std::string& message) {
    constexpr const char* kTitle = "Write into the sources' folder?";
    if (*ask) {
        ImGui::OpenPopup(kTitle);
        *ask = false;
    }
    centre_next_window();
    SourceDirAnswer answer = SourceDirAnswer::None;
    if (ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::PushTextWrapPos(520.0f);
        ImGui::TextUnformatted(message.c_str());
        ImGui::TextUnformatted(
            "Writing there replaces the model's own texture files. The "
            "originals cannot be recovered from texstitch.");
        ImGui::PopTextWrapPos();
        if (ImGui::Button("Overwrite the sources", ImVec2(200, 0))) {
            ImGui::CloseCurrentPopup();
            answer = SourceDirAnswer::Overwrite;
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(120, 0)) || escape_pressed()) {
            ImGui::CloseCurrentPopup();
            answer = SourceDirAnswer::Cancel;
        }
        ImGui::EndPopup();
    }
    return answer;
}

}  // namespace texstitch::editor
