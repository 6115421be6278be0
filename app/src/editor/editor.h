// texstitch editor: the window's contents. The Editor owns the document, the renderer, the
// camera and the panels' state; each frame it draws the panels (free functions, one file each:
// panels/panels.h), commits what they changed into the document, runs the commands they and the
// shortcuts ask for (editor/actions.h), then draws the viewport: the model and the texture cubes.
//
// The Editor draws into whatever GL context is current and reads its input from Dear ImGui's IO:
// the GLFW host (host_glfw.cpp) fills it from the window, the offscreen tests fill it by hand, so
// the tests drive exactly the code the artist's clicks do. Keys follow GLFW's codes
// (editor/keys.h), which is what ImGui's GLFW backend feeds in.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/actions.h"
#include "editor/document.h"
#include "editor/gizmo.h"
#include "editor/panels/panels.h"
#include "editor/view_options.h"
#include "texstitch/engine/renderer.h"

struct ImGuiIO;

namespace texstitch::editor {

class Editor {
  public:
    // Needs a current OpenGL 3.3+ core context. Creates the Dear ImGui context and its OpenGL3
    // renderer; the host adds its platform backend afterwards (or fills ImGuiIO itself).
    Editor();
    ~Editor();
    Editor(const Editor&) = delete;
    Editor& operator=(const Editor&) = delete;

    // Shaders and fonts. Returns "" or the reason the editor cannot draw.
    std::string init();

    // Opens a model or project; errors go to the status bar and the log, the current document
    // stays. Returns "" or the error.
    std::string open(const std::string& path);
    // Files dropped on the window: a model or project opens, an image becomes a new stitch at
    // the centre of the view.
    void drop_files(const std::vector<std::string>& paths);

    // Builds and draws one frame into the current framebuffer (bound by the host), from the
    // input the host put into ImGuiIO.
    void frame();

    // The window's close button: asks about unsaved changes first.
    void request_quit();
    bool quit_confirmed() const { return quit_confirmed_; }
    std::string window_title() const;

    // GLFW's key codes for the named keys ImGui needs (the same the GLFW backend sets).
    static void set_default_key_map(ImGuiIO& io);

    // State, for the host, the tests and the benchmarks.
    Document& document() { return document_; }
    engine::OrbitCamera& camera() { return camera_; }
    engine::ViewSettings& view_settings() { return view_.render; }
    ViewOptions& view_options() { return view_; }
    // Crash recovery (Document::autosave): every kAutosaveSeconds of frames with unsaved
    // changes the project goes to a recovery file; opening a file that has one offers it back
    // in a modal, which these answer too.
    static constexpr float kAutosaveSeconds = 20.0f;
    bool recovery_offered() const;
    void recover_autosave(bool take);
    void set_boxes_shown(BoxesShown shown);
    BoxesShown boxes_shown() const;
    engine::Renderer& renderer() { return *renderer_; }
    int selected() const { return selected_; }
    void select(int stitch);
    GizmoMode gizmo_mode() const { return gizmo_mode_; }
    bool following_camera() const { return following_; }
    // The viewport in window pixels (y down): x, y, width, height.
    engine::Viewport viewport() const { return viewport_; }
    GizmoView gizmo_view() const;
    const FrameStats& stats() const { return stats_; }
    const std::vector<LogEntry>& log() const { return log_; }
    const std::string& status() const { return status_.text; }
    // Fits the camera to the model (the F key).
    void frame_model();

  private:
    struct Ui;
    void info(const std::string& text);
    void warn(const std::string& text);
    void error(const std::string& text);
    // The one door of every edit into the document: a new undo step, or the current one amended
    // when `gesture` goes on from the previous edit's.
    void commit(io::Project next, Gesture gesture);
    void commit_stitch(int index, io::ProjectStitch stitch, Gesture gesture);
    void commit_box(int index, const Box& box, Gesture gesture);
    void run(Command command);
    // The viewport's centre, and the model's surface under a viewport pixel (y down).
    glm::vec2 view_centre() const;
    std::optional<SurfaceHit> surface_at(glm::vec2 viewport_px) const;
    void panels();
    void modals();
    void shortcuts();
    void update_follow();
    void start_follow();
    void end_follow(bool keep);
    void add_stitch_at_view_centre(const std::string& image);
    void upload_preview();
    void refresh_highlight();
    void draw_texture_view();
    void draw_viewport();
    void do_open(const std::string& path);
    void do_save(const std::string& path);
    void do_export(const std::string& folder, bool allow_source_dir);
    void delete_selected();
    void duplicate_selected();
    void move_selected(int by);
    // Keeps the selection within the stack after an edit that may have shortened it.
    void clamp_selection();
    // The selected stitch of the current project, or nullptr; valid until the next edit.
    const io::ProjectStitch* selected_stitch() const;
    int detail_texture(const io::ProjectStitch& stitch);

    Document document_;
    std::unique_ptr<engine::Renderer> renderer_;
    std::unique_ptr<Ui> ui_;
    engine::OrbitCamera camera_;
    ViewOptions view_;
    engine::Viewport viewport_;
    GizmoMode gizmo_mode_ = GizmoMode::Translate;
    int selected_ = -1;
    bool following_ = false;
    bool quit_confirmed_ = false;
    Gesture active_gesture_ = Gesture::None;  // the last edit's, while its gesture goes on
    std::vector<LogEntry> log_;
    LogEntry status_;  // the latest message
    FrameStats stats_;
};

}  // namespace texstitch::editor
