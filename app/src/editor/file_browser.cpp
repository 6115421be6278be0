#include "editor/file_browser.h"

#include <algorithm>
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "texstitch/io/files.h"

namespace fs = std::filesystem;

namespace texstitch::editor {

namespace {

const char* title_of(FileBrowser::Purpose p) {
    switch (p) {
        case FileBrowser::Purpose::OpenFile:
            return "Open model or project###filebrowser";
        case FileBrowser::Purpose::AddImage:
            return "Add a stitch from an image###filebrowser";
        case FileBrowser::Purpose::SaveProject:
            return "Save project as###filebrowser";
        case FileBrowser::Purpose::ExportFolder:
            return "Export textures into a folder###filebrowser";
        case FileBrowser::Purpose::AddMap:
            return "Add a map to the stitch###filebrowser";
        case FileBrowser::Purpose::ChooseMask:
            return "Choose the stitch's mask###filebrowser";
        case FileBrowser::Purpose::ReplaceDetail:
            return "Replace the stitch's detail image###filebrowser";
    }
    return "###filebrowser";
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::vector<std::string> FileBrowser::extensions(Purpose purpose) {
    switch (purpose) {
        case Purpose::OpenFile:
            return {".gltf", ".glb", ".obj", ".fbx", ".dae", ".3ds", ".json"};
        case Purpose::AddImage:
        case Purpose::AddMap:
        case Purpose::ChooseMask:
        case Purpose::ReplaceDetail:
            return {".png", ".jpg", ".jpeg", ".tga", ".tif", ".tiff", ".exr", ".bmp"};
        case Purpose::SaveProject:
            return {".json"};
        case Purpose::ExportFolder:
            return {};
    }
    return {};
}

void FileBrowser::open(Purpose purpose, const std::string& folder, const std::string& file_name) {
    purpose_ = purpose;
    std::error_code ec;
    folder_ = folder.empty() ? fs::current_path(ec).string() : folder;
    file_name_ = file_name;
    error_.clear();
    open_ = true;
    just_opened_ = true;
    refresh();
}

void FileBrowser::refresh() {
    entries_.clear();
    error_.clear();
    std::error_code ec;
    const std::vector<std::string> exts = extensions(purpose_);
    for (fs::directory_iterator it(folder_, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code e2;
        const bool dir = it->is_directory(e2);
        if (!dir) {
            if (purpose_ == Purpose::ExportFolder) continue;
            const std::string ext = io::lower_extension(name);
            if (std::find(exts.begin(), exts.end(), ext) == exts.end()) continue;
        }
        entries_.push_back({name, dir});
    }
    if (ec) error_ = folder_ + ": " + ec.message();
    std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
        if (a.directory != b.directory) return a.directory;
        return lower(a.name) < lower(b.name);
    });
}

bool FileBrowser::draw(std::string* out) {
    if (!open_) return false;
    const char* title = title_of(purpose_);
    if (just_opened_) {
        ImGui::OpenPopup(title);
        just_opened_ = false;
    }
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.5f),
                            ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(
        ImVec2(std::min(720.0f, vp->Size.x * 0.9f), std::min(520.0f, vp->Size.y * 0.85f)),
        ImGuiCond_Appearing);
    bool chosen = false;
    bool keep = true;
    if (ImGui::BeginPopupModal(title, &keep)) {
        if (ImGui::Button("Up")) {
            folder_ = fs::path(folder_).parent_path().string();
            refresh();
        }
        ImGui::SameLine();
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::InputText("##folder", &folder_, ImGuiInputTextFlags_EnterReturnsTrue)) refresh();
        const float footer = ImGui::GetFrameHeightWithSpacing() * 2.2f;
        ImGui::BeginChild("##entries", ImVec2(0, -footer), true);
        std::string enter;
        for (const Entry& e : entries_) {
            const std::string label = (e.directory ? "[dir]  " : "       ") + e.name;
            const bool selected = !e.directory && e.name == file_name_;
            if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
                if (e.directory) {
                    if (ImGui::IsMouseDoubleClicked(0)) enter = e.name;
                } else {
                    file_name_ = e.name;
                    if (ImGui::IsMouseDoubleClicked(0)) {
                        *out = (fs::path(folder_) / file_name_).string();
                        chosen = true;
                    }
                }
            }
        }
        if (entries_.empty()) ImGui::TextDisabled(error_.empty() ? "(nothing to show here)" : "");
        ImGui::EndChild();
        if (!enter.empty()) {
            folder_ = (fs::path(folder_) / enter).lexically_normal().string();
            refresh();
        }
        if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
        if (purpose_ != Purpose::ExportFolder) {
            ImGui::SetNextItemWidth(-200.0f);
            if (ImGui::InputText("File name", &file_name_, ImGuiInputTextFlags_EnterReturnsTrue) &&
                !file_name_.empty()) {
                *out = (fs::path(folder_) / file_name_).string();
                chosen = true;
            }
        } else {
            ImGui::TextWrapped("Export into: %s", folder_.c_str());
        }
        const char* ok = purpose_ == Purpose::SaveProject    ? "Save"
                         : purpose_ == Purpose::ExportFolder ? "Export here"
                                                             : "Open";
        const bool can = purpose_ == Purpose::ExportFolder || !file_name_.empty();
        if (!can) ImGui::BeginDisabled();
        if (ImGui::Button(ok, ImVec2(120, 0))) {
            *out = purpose_ == Purpose::ExportFolder ? folder_
                                                     : (fs::path(folder_) / file_name_).string();
            chosen = true;
        }
        if (!can) ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(120, 0)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            keep = false;
        if (chosen || !keep) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    } else {
        keep = false;
    }
    if (chosen || !keep) open_ = false;
    if (chosen && purpose_ == Purpose::SaveProject && io::lower_extension(*out) != ".json")
        *out += ".json";
    return chosen;
}

}  // namespace texstitch::editor
