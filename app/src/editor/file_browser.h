// texstitch editor: the file dialog, drawn with Dear ImGui so it works the same in a window,
// under Xvfb and in the offscreen tests (no desktop portal needed). Lists one folder, filters by
// extension, and returns the chosen file or folder.
#pragma once

#include <string>
#include <vector>

namespace texstitch::editor {

class FileBrowser {
  public:
    enum class Purpose {
        OpenFile,
        AddImage,
        SaveProject,
        ExportFolder,
        AddMap,
        ChooseMask,
        ReplaceDetail
    };

    void open(Purpose purpose, const std::string& folder, const std::string& file_name = "");
    bool is_open() const { return open_; }
    Purpose purpose() const { return purpose_; }

    // Draws the dialog while it is open. Returns true on the frame a path was chosen (*out).
    bool draw(std::string* out);

    // The extensions a purpose lists (lower case, with the dot); empty for folders.
    static std::vector<std::string> extensions(Purpose purpose);

  private:
    void refresh();
    struct Entry {
        std::string name;
        bool directory = false;
    };
    bool open_ = false;
    bool just_opened_ = false;
    Purpose purpose_ = Purpose::OpenFile;
    std::string folder_;
    std::string file_name_;
    std::string error_;
    std::vector<Entry> entries_;
};

}  // namespace texstitch::editor
