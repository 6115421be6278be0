// texstitch editor: the window, composed of its panels. Editor::frame draws them in this order,
// each a free function in its own file under panels/ (declared in panels/panels.h), then commits
// what they changed and runs what they asked for:
//
//   menu_bar         menu_bar.cpp        File, Edit, View menus; handle mode; camera-follow
//   layers_panel     layers_panel.cpp    the stack: show/hide, select, add, duplicate, reorder
//   stitch_panel     stitch_panel.cpp    the selected stitch: maps, options, box, result
//   texture_panel    texture_panel.cpp   a target texture with the stitched result and its UVs
//   warnings_panel   warnings_panel.cpp  every stitch's warnings and errors; face highlight
//   log_panel        log_panel.cpp       the session's messages
//   status_bar       status_bar.cpp      the latest message; triangles, stitches, timings
//   viewport_window  viewport_window.cpp navigation, handles, surface drag, notes on top
//   recover_modal, unsaved_changes_modal, source_dir_modal   modals.cpp
//
// and then, in this file: the file dialog's answer, the shortcuts, camera-follow, the live
// preview's upload, and the GL drawing of the model, the cubes and the texture view. The layout
// is panels/layout.cpp's.
#include "editor/editor.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "editor/file_browser.h"
#include "editor/keys.h"
#include "editor/panels/common.h"
#include "editor/placement.h"
#include "texstitch/io/files.h"

namespace fs = std::filesystem;

namespace texstitch::editor {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Dirty rects grouped per image, so that each texture is uploaded (and its mipmaps rebuilt) once.
std::map<int, std::vector<Rect>> by_image(const std::vector<ImageRect>& dirty) {
    std::map<int, std::vector<Rect>> out;
    for (const auto& [image, rect] : dirty) out[image].push_back(rect);
    return out;
}

bool is_image_path(const std::string& path) {
    const std::vector<std::string> exts = FileBrowser::extensions(FileBrowser::Purpose::AddImage);
    return std::find(exts.begin(), exts.end(), io::lower_extension(path)) != exts.end();
}

}  // namespace

// State that lives between frames: the panels' own, and the editor's.
struct Editor::Ui {
    Layout layout;  // this frame's
    FileBrowser browser;
    StitchPanelState stitch;
    TextureViewState texture;
    WarningsPanelState warnings;
    ViewportState viewport;
    bool scroll_log = false;
    // Camera-follow: whether it made an undo step (Esc undoes it), and the box's size as a
    // fraction of the view.
    bool follow_pushed = false;
    float follow_fraction = 0.3f;
    // Pending actions waiting for the unsaved-changes answer.
    enum class Pending { None, Open, Quit };
    Pending pending = Pending::None;
    std::string pending_path;
    bool ask_unsaved = false;
    // Crash recovery: seconds since the last autosave, and a recovery file found on open.
    float since_autosave = 0.0f;
    bool ask_recover = false;
    io::Project recovered;
    std::string recovered_when;
    // Export into the sources' folder needs a yes.
    bool ask_source_dir = false;
    std::string export_folder;
    std::string source_dir_message;
    // The stitch an AddMap or ChooseMask dialog is for.
    int map_stitch = -1;
    // Per detail path: the renderer's texture id.
    std::map<std::string, int> detail_ids;
    // What the texture view wants this frame, what its texture last got drawn with, and that
    // texture's GL name: it is redrawn only when one of them differs or the texels changed.
    TextureView texture_wanted, texture_drawn;
    unsigned texture_name = 0;
    // The faces highlighted on the model.
    std::vector<FaceRef> highlighted;
};

Editor::Editor() : renderer_(std::make_unique<engine::Renderer>()), ui_(std::make_unique<Ui>()) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // a fixed layout: nothing to remember between runs
    io.LogFilename = nullptr;
    set_default_key_map(io);
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.WindowBorderSize = 1.0f;
    style.ItemSpacing = ImVec2(8, 5);
    camera_.yaw = 0.0f;
    camera_.pitch = 0.15f;
}

Editor::~Editor() {
    // A clean close: the artist saved or chose not to; nothing is left to recover.
    if (document_.loaded() && !ui_->ask_recover) document_.discard_recovery();
    ImGui_ImplOpenGL3_Shutdown();
    renderer_.reset();
    ImGui::DestroyContext();
}

void Editor::set_default_key_map(ImGuiIO& io) {
    io.KeyMap[ImGuiKey_Tab] = kKeyTab;
    io.KeyMap[ImGuiKey_LeftArrow] = kKeyLeft;
    io.KeyMap[ImGuiKey_RightArrow] = kKeyRight;
    io.KeyMap[ImGuiKey_UpArrow] = kKeyUp;
    io.KeyMap[ImGuiKey_DownArrow] = kKeyDown;
    io.KeyMap[ImGuiKey_PageUp] = kKeyPageUp;
    io.KeyMap[ImGuiKey_PageDown] = kKeyPageDown;
    io.KeyMap[ImGuiKey_Home] = kKeyHome;
    io.KeyMap[ImGuiKey_End] = kKeyEnd;
    io.KeyMap[ImGuiKey_Insert] = kKeyInsert;
    io.KeyMap[ImGuiKey_Delete] = kKeyDelete;
    io.KeyMap[ImGuiKey_Backspace] = kKeyBackspace;
    io.KeyMap[ImGuiKey_Space] = kKeySpace;
    io.KeyMap[ImGuiKey_Enter] = kKeyEnter;
    io.KeyMap[ImGuiKey_Escape] = kKeyEscape;
    io.KeyMap[ImGuiKey_KeyPadEnter] = kKeyKeypadEnter;
    io.KeyMap[ImGuiKey_A] = 'A';
    io.KeyMap[ImGuiKey_C] = 'C';
    io.KeyMap[ImGuiKey_V] = 'V';
    io.KeyMap[ImGuiKey_X] = 'X';
    io.KeyMap[ImGuiKey_Y] = 'Y';
    io.KeyMap[ImGuiKey_Z] = 'Z';
}

std::string Editor::init() {
    std::string err = renderer_->init();
    if (!err.empty()) return err;
    ImGuiIO& io = ImGui::GetIO();
    // DejaVu Sans (Debian's fonts-dejavu-core) reads better than ImGui's bitmap font.
    const char* fonts[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                           "/usr/share/fonts/dejavu/DejaVuSans.ttf"};
    for (const char* f : fonts) {
        std::error_code ec;
        if (fs::exists(f, ec) && io.Fonts->AddFontFromFileTTF(f, 15.0f)) break;
    }
    if (io.Fonts->Fonts.empty()) io.Fonts->AddFontDefault();
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) return "the ImGui OpenGL 3 renderer failed";
    return {};
}

void Editor::info(const std::string& text) {
    log_.push_back({LogEntry::Level::Info, text});
    status_ = {LogEntry::Level::Info, text};
    ui_->scroll_log = true;
}
void Editor::warn(const std::string& text) {
    log_.push_back({LogEntry::Level::Warning, text});
    status_ = {LogEntry::Level::Warning, "Warning: " + text};
    ui_->scroll_log = true;
}
void Editor::error(const std::string& text) {
    log_.push_back({LogEntry::Level::Error, text});
    status_ = {LogEntry::Level::Error, "Error: " + text};
    ui_->scroll_log = true;
}

std::string Editor::open(const std::string& path) {
    if (following_) end_follow(false);
    std::vector<std::string> warnings;
    const std::string err = document_.open(path, &warnings);
    if (!err.empty()) {
        error(err);
        return err;
    }
    for (const std::string& w : warnings) warn(w);
    for (auto& [p, id] : ui_->detail_ids) renderer_->remove_detail(id);
    ui_->detail_ids.clear();
    renderer_->set_scene(document_.scene(), document_.source_images());
    ui_->stitch.model_extent = renderer_->bounds_max() - renderer_->bounds_min();
    ui_->texture_drawn = TextureView{};  // new textures: the texture view is redrawn
    ui_->highlighted.clear();
    renderer_->set_highlight({});
    ui_->texture.image = -1;  // the wireframe switch stays as the artist left it
    ui_->texture.follow = true;
    ui_->texture.zoom = 1.0f;
    ui_->texture.centre = glm::vec2(0.5f);
    ui_->warnings.chosen = WarningRef{};
    selected_ = document_.project().stitches.empty()
                    ? -1
                    : static_cast<int>(document_.project().stitches.size()) - 1;
    frame_model();
    // Bring the preview up to date now, so that the first frame shows the stitched result, and
    // the draft too, so that the first drag does not pay for its first full stitch.
    upload_preview();
    document_.update_draft(nullptr);
    info("Opened " + path + " (" + with_commas(document_.stitcher().triangle_count()) +
         " triangles, " + std::to_string(document_.project().stitches.size()) + " stitches)");
    // A session that did not end cleanly left its unsaved work: offer it back.
    io::Project recovered;
    std::string when;
    if (editor::Document::find_recovery(document_.recovery_dir(), path, &recovered, &when) &&
        io::project_to_json(recovered) != io::project_to_json(document_.project())) {
        ui_->recovered = std::move(recovered);
        ui_->recovered_when = when;
        ui_->ask_recover = true;
    }
    ui_->since_autosave = 0.0f;
    return {};
}

bool Editor::recovery_offered() const {
    return ui_->ask_recover;
}

void Editor::recover_autosave(bool take) {
    if (!ui_->ask_recover) return;
    ui_->ask_recover = false;
    if (take) {
        document_.recover(ui_->recovered);
        selected_ = document_.project().stitches.empty()
                        ? -1
                        : static_cast<int>(document_.project().stitches.size()) - 1;
        info("Recovered the work autosaved at " + ui_->recovered_when + " (unsaved)");
    } else {
        document_.discard_recovery();
        info("Discarded the autosaved work");
    }
}

void Editor::frame_model() {
    if (!document_.loaded()) return;
    camera_.frame(renderer_->bounds_min(), renderer_->bounds_max());
}

void Editor::select(int stitch) {
    const int n = document_.loaded() ? static_cast<int>(document_.project().stitches.size()) : 0;
    selected_ = stitch >= 0 && stitch < n ? stitch : -1;
    ui_->warnings.chosen = WarningRef{};
    if (ui_->texture.follow) ui_->texture.image = -1;
}

const io::ProjectStitch* Editor::selected_stitch() const {
    if (!document_.loaded() || selected_ < 0) return nullptr;
    return &document_.project().stitches[static_cast<std::size_t>(selected_)];
}

void Editor::clamp_selection() {
    if (selected_ >= static_cast<int>(document_.loaded() ? document_.project().stitches.size() : 0))
        selected_ = -1;
}

std::string Editor::window_title() const {
    std::string t = document_.title();
    if (document_.modified()) t += " *";
    return t == "texstitch" ? t : t + " - texstitch";
}

GizmoView Editor::gizmo_view() const {
    return editor::gizmo_view(camera_, viewport_.width, viewport_.height);
}

glm::vec2 Editor::view_centre() const {
    return 0.5f *
           glm::vec2(static_cast<float>(viewport_.width), static_cast<float>(viewport_.height));
}

std::optional<SurfaceHit> Editor::surface_at(glm::vec2 viewport_px) const {
    return pick_surface(document_.scene(), gizmo_view(), viewport_px);
}

void Editor::commit(io::Project next, Gesture gesture) {
    const bool same = gesture != Gesture::None && gesture == active_gesture_;
    document_.edit(std::move(next), !same);
    active_gesture_ = gesture;
}

void Editor::commit_stitch(int index, io::ProjectStitch stitch, Gesture gesture) {
    io::Project p = document_.project();
    p.stitches[static_cast<std::size_t>(index)] = std::move(stitch);
    commit(std::move(p), gesture);
}

void Editor::commit_box(int index, const Box& box, Gesture gesture) {
    io::Project p = document_.project();
    p.stitches[static_cast<std::size_t>(index)].box = box;
    commit(std::move(p), gesture);
}

int Editor::detail_texture(const io::ProjectStitch& stitch) {
    // The front face shows what the artist recognises the detail by: its colour map when it has
    // one (a scar's normal map is only a blue picture), else its own detail.
    std::string shown = stitch.detail;
    const MapKind own = resolve_map_kind(stitch.options.source, stitch.options.target);
    if (own != MapKind::Color && own != MapKind::Emissive) {
        for (const io::ProjectMap& m : stitch.maps) {
            if (m.kind == MapKind::Color) {
                shown = m.image;
                break;
            }
        }
    }
    const std::string path = io::resolve_path(document_.project(), shown);
    auto it = ui_->detail_ids.find(path);
    if (it != ui_->detail_ids.end()) return it->second;
    const LoadedDetail& d = document_.image_of(shown);
    const int id = d.error.empty() ? renderer_->add_detail(d.image) : -1;
    ui_->detail_ids[path] = id;
    return id;
}

void Editor::upload_preview() {
    stats_.draft = false;
    std::vector<ImageRect> dirty;
    // While a drag moves a stitch over large textures, the draft (reduced resolution, drawn from
    // its own small textures) keeps the view interactive; the first frame after the drag
    // re-stitches exactly and shows the images' own textures again.
    const ViewportState::Drag drag = ui_->viewport.drag;
    const bool dragging = drag == ViewportState::Drag::Gizmo ||
                          drag == ViewportState::Drag::Surface || following_ ||
                          (active_gesture_ != Gesture::None && ImGui::IsAnyItemActive());
    if (dragging && document_.draft_scale() > 1) {
        stats_.restitched = stats_.draft = document_.update_draft(&dirty);
        if (!stats_.restitched) return;
        stats_.stitch_ms = document_.last_draft_ms();
        const auto t1 = Clock::now();
        for (const auto& [image, rects] : by_image(dirty))
            renderer_->update_draft(
                image, document_.draft_images()[static_cast<std::size_t>(image)], rects);
        stats_.upload_ms = ms_since(t1);
        return;
    }
    stats_.restitched = document_.update_preview(&dirty);
    renderer_->clear_drafts();
    if (!stats_.restitched) return;
    stats_.stitch_ms = document_.last_stitch_ms();
    const auto t1 = Clock::now();
    for (const auto& [image, rects] : by_image(dirty))
        renderer_->update_image(image, document_.preview_images()[static_cast<std::size_t>(image)],
                                rects);
    stats_.upload_ms = ms_since(t1);
}

void Editor::refresh_highlight() {
    std::vector<FaceRef> faces;
    const StackReport& report = document_.report();
    const std::vector<int>& owners = document_.report_stitches();
    const WarningRef& chosen = ui_->warnings.chosen;
    if (ui_->warnings.highlight) {
        for (std::size_t r = 0; r < report.stitches.size(); ++r) {
            const bool chosen_stitch = chosen.report >= 0
                                           ? static_cast<int>(r) == chosen.report
                                           : (r < owners.size() && owners[r] == selected_);
            if (!chosen_stitch) continue;
            const std::vector<Warning>& ws = report.stitches[r].warnings;
            for (std::size_t w = 0; w < ws.size(); ++w) {
                if (chosen.warning >= 0 && static_cast<int>(w) != chosen.warning) continue;
                faces.insert(faces.end(), ws[w].faces.begin(), ws[w].faces.end());
            }
        }
    }
    const bool same = faces.size() == ui_->highlighted.size() &&
                      std::equal(faces.begin(), faces.end(), ui_->highlighted.begin(),
                                 [](const FaceRef& a, const FaceRef& b) {
                                     return a.primitive == b.primitive && a.triangle == b.triangle;
                                 });
    if (same) return;
    ui_->highlighted = faces;
    renderer_->set_highlight(faces);
}

// ---------------------------------------------------------------------------------------------
// Opening, saving, exporting

void Editor::do_open(const std::string& path) {
    if (document_.modified()) {
        ui_->pending = Ui::Pending::Open;
        ui_->pending_path = path;
        ui_->ask_unsaved = true;
        return;
    }
    open(path);
}

void Editor::do_save(const std::string& path) {
    if (path.empty()) {
        const fs::path model(document_.model().path);
        ui_->browser.open(FileBrowser::Purpose::SaveProject, document_.project().directory,
                          model.stem().string() + ".json");
        return;
    }
    const std::string err = document_.save(path);
    if (!err.empty()) {
        error(err);
        return;
    }
    info("Saved " + path);
    if (ui_->pending == Ui::Pending::Quit) quit_confirmed_ = true;
    if (ui_->pending == Ui::Pending::Open) {
        ui_->pending = Ui::Pending::None;
        open(ui_->pending_path);
    }
}

void Editor::do_export(const std::string& folder, bool allow_source_dir) {
    app::ExitCode code = app::kExitOk;
    std::vector<std::string> written;
    const std::string err = document_.export_textures(folder, allow_source_dir, &code, &written);
    if (!err.empty()) {
        if (code == app::kExitUsage && !allow_source_dir) {
            ui_->ask_source_dir = true;
            ui_->export_folder = folder;
            ui_->source_dir_message = err;
            return;
        }
        error(err);
        return;
    }
    if (written.empty()) {
        warn("Export: no stitch changed any texture, nothing was written to " + folder);
        return;
    }
    std::string names;
    for (const std::string& w : written) names += (names.empty() ? "" : ", ") + io::file_name(w);
    info("Exported " + std::to_string(written.size()) + " texture(s) into " + folder + ": " +
         names);
}

void Editor::drop_files(const std::vector<std::string>& paths) {
    for (const std::string& p : paths) {
        if (is_image_path(p)) {
            if (!document_.loaded()) {
                error(p + ": open a model before adding a detail image");
                continue;
            }
            add_stitch_at_view_centre(p);
        } else {
            do_open(p);
            break;
        }
    }
}

void Editor::request_quit() {
    if (!document_.modified()) {
        quit_confirmed_ = true;
        return;
    }
    ui_->pending = Ui::Pending::Quit;
    ui_->ask_unsaved = true;
}

// ---------------------------------------------------------------------------------------------
// Stitch operations

void Editor::set_boxes_shown(BoxesShown shown) {
    view_.boxes = shown;
}

BoxesShown Editor::boxes_shown() const {
    return view_.boxes;
}

void Editor::add_stitch_at_view_centre(const std::string& image) {
    if (following_) end_follow(true);
    io::ImageFileInfo header;
    const std::string err = io::read_image_info(image, &header);
    if (!err.empty()) {
        error(err);
        return;
    }
    const float aspect = header.height > 0
                             ? static_cast<float>(header.width) / static_cast<float>(header.height)
                             : 1.0f;
    const GizmoView gv = gizmo_view();
    const auto hit = surface_at(view_centre());
    const float distance = hit ? hit->distance : camera_.distance;
    const float view_height = camera_.view_height(distance);
    Box box;
    box.size.y = 0.25f * view_height;
    box.size.x = box.size.y * aspect;
    box.size.z = 0.5f * std::max(box.size.x, box.size.y);
    if (hit) {
        box = place_on_surface(box, *hit);
    } else {
        box = follow_camera(box, gv.camera, 0.25f);
    }
    int index = -1;
    const std::string e = document_.add_stitch(image, box, &index);
    if (!e.empty()) {
        error(e);
        return;
    }
    active_gesture_ = Gesture::None;
    select(index);
    info("Added stitch '" + document_.project().stitches[static_cast<std::size_t>(index)].name +
         "'" + (hit ? "" : " (nothing under the view centre: placed facing the camera)"));
}

void Editor::delete_selected() {
    if (selected_ < 0) return;
    io::Project p = document_.project();
    const std::string name = p.stitches[static_cast<std::size_t>(selected_)].name;
    p.stitches.erase(p.stitches.begin() + selected_);
    commit(std::move(p), Gesture::None);
    select(std::min(selected_, static_cast<int>(document_.project().stitches.size()) - 1));
    info("Deleted stitch '" + name + "'");
}

void Editor::duplicate_selected() {
    if (selected_ < 0) return;
    io::Project p = document_.project();
    io::ProjectStitch s = p.stitches[static_cast<std::size_t>(selected_)];
    s.name = unique_stitch_name(p, s.name + " copy");
    p.stitches.insert(p.stitches.begin() + selected_ + 1, s);
    commit(std::move(p), Gesture::None);
    select(selected_ + 1);
}

void Editor::move_selected(int by) {
    if (selected_ < 0) return;
    const int to = selected_ + by;
    io::Project p = document_.project();
    if (to < 0 || to >= static_cast<int>(p.stitches.size())) return;
    std::swap(p.stitches[static_cast<std::size_t>(selected_)],
              p.stitches[static_cast<std::size_t>(to)]);
    commit(std::move(p), Gesture::None);
    selected_ = to;
}

void Editor::start_follow() {
    if (selected_ < 0 || following_) return;
    following_ = true;
    const Box& box = document_.project().stitches[static_cast<std::size_t>(selected_)].box;
    const float view_height = camera_.view_height();
    ui_->follow_fraction = std::clamp(box.size.y / std::max(view_height, 1e-6f), 0.02f, 2.0f);
    ui_->follow_pushed = false;
    active_gesture_ = Gesture::None;
    update_follow();
    info(
        "Camera-follow: orbit, pan and zoom to aim the cube; click, C or Enter drops it, Esc "
        "cancels");
}

void Editor::update_follow() {
    if (!following_ || selected_ < 0) return;
    const Box& box = document_.project().stitches[static_cast<std::size_t>(selected_)].box;
    const GizmoView gv = gizmo_view();
    Box next = follow_camera(box, gv.camera, ui_->follow_fraction);
    // Aim at the surface under the view's centre, when there is one.
    if (const auto hit = surface_at(view_centre())) next.center = hit->point;
    if (next == box) return;
    if (active_gesture_ != Gesture::CameraFollow) ui_->follow_pushed = true;
    commit_box(selected_, next, Gesture::CameraFollow);
}

void Editor::end_follow(bool keep) {
    if (!following_) return;
    following_ = false;
    active_gesture_ = Gesture::None;
    if (!keep) {
        // Back to the state before the follow began: its undo step, if it made one, is undone.
        if (ui_->follow_pushed) document_.undo();
        info("Camera-follow cancelled");
    } else {
        info("Cube dropped");
    }
}

void Editor::run(Command command) {
    const bool loaded = document_.loaded();
    auto browse = [&](FileBrowser::Purpose purpose) {
        ui_->browser.open(purpose, loaded ? document_.project().directory : "");
    };
    switch (command) {
        case Command::None:
            break;
        case Command::OpenFile:
            browse(FileBrowser::Purpose::OpenFile);
            break;
        case Command::Save:
            if (loaded) do_save(document_.project_path());
            break;
        case Command::SaveAs:
            if (loaded) do_save("");
            break;
        case Command::Export:
            if (loaded) browse(FileBrowser::Purpose::ExportFolder);
            break;
        case Command::Quit:
            request_quit();
            break;
        case Command::Undo:
            document_.undo();
            clamp_selection();
            break;
        case Command::Redo:
            document_.redo();
            clamp_selection();
            break;
        case Command::AddStitch:
            if (loaded) browse(FileBrowser::Purpose::AddImage);
            break;
        case Command::AddMap:
        case Command::ChooseMask:
            if (!loaded || selected_ < 0) break;
            ui_->map_stitch = selected_;
            browse(command == Command::AddMap ? FileBrowser::Purpose::AddMap
                                              : FileBrowser::Purpose::ChooseMask);
            break;
        case Command::DuplicateStitch:
            duplicate_selected();
            break;
        case Command::DeleteStitch:
            delete_selected();
            break;
        case Command::MoveStitchUp:
            move_selected(+1);
            break;
        case Command::MoveStitchDown:
            move_selected(-1);
            break;
        case Command::FrameModel:
            frame_model();
            break;
        case Command::StartFollow:
            start_follow();
            break;
        case Command::DropCube:
            end_follow(true);
            break;
        case Command::CancelFollow:
            end_follow(false);
            break;
    }
}

// ---------------------------------------------------------------------------------------------
// The frame

void Editor::frame() {
    const auto t0 = Clock::now();
    ImGuiIO& io = ImGui::GetIO();
    if (io.DisplaySize.x <= 0.0f || io.DisplaySize.y <= 0.0f) return;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ui_->layout = compute_layout();
    const PanelRect& v = ui_->layout.viewport;
    viewport_ = {static_cast<int>(v.x), static_cast<int>(v.y), static_cast<int>(v.width),
                 static_cast<int>(v.height)};
    const bool dragging = ui_->viewport.drag != ViewportState::Drag::None;
    if (!ImGui::IsAnyItemActive() && !dragging && !following_) active_gesture_ = Gesture::None;
    stats_.restitched = false;
    stats_.stitch_ms = stats_.upload_ms = 0.0;
    // Autosave for crash recovery, between drags (not while one is changing the project).
    ui_->since_autosave += io.DeltaTime;
    if (ui_->since_autosave >= kAutosaveSeconds && document_.loaded() && !ui_->ask_recover &&
        !dragging && !following_) {
        ui_->since_autosave = 0.0f;
        const std::string e = document_.autosave();
        if (!e.empty()) warn("Autosave failed: " + e);
    }
    clamp_selection();

    panels();
    modals();
    shortcuts();
    update_follow();

    // The live preview: re-stitch what this frame changed and show it in this frame, in the
    // viewport and in the texture view (ImGui samples the view's texture when it renders).
    upload_preview();
    refresh_highlight();
    draw_texture_view();
    ImGui::Render();
    draw_viewport();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glFinish();
    stats_.frame_ms = ms_since(t0);
}

// Draws every panel and commits what each changed, in the order the index at the top lists.
void Editor::panels() {
    const Layout& l = ui_->layout;
    Command command = Command::None;

    const MenuBarState menu{document_.loaded(), document_.can_undo(), document_.can_redo(),
                            selected_ >= 0, following_};
    menu_bar(view_, gizmo_mode_, menu, &command);
    run(command);

    int clicked = -1, toggled = -1;
    if (layers_panel(l.layers, document_, selected_, &clicked, &toggled, &command)) {
        if (toggled >= 0) {
            io::ProjectStitch s = document_.project().stitches[static_cast<std::size_t>(toggled)];
            s.visible = !s.visible;
            commit_stitch(toggled, std::move(s), Gesture::None);
        }
        if (clicked >= 0) select(clicked);
    }
    run(command);

    // The Stitch panel edits a copy of the selected stitch only.
    std::optional<io::ProjectStitch> shown;
    if (const io::ProjectStitch* s = selected_stitch()) shown = *s;
    Gesture gesture = Gesture::None;
    if (stitch_panel(l.stitch, shown ? &*shown : nullptr, selected_, document_, ui_->stitch,
                     &gesture, &command))
        commit_stitch(selected_, std::move(*shown), gesture);
    run(command);

    texture_panel(l.texture, document_, selected_, ui_->texture_name, ui_->texture,
                  &ui_->texture_wanted);

    WarningPick pick;
    warnings_panel(l.warnings, document_, ui_->warnings, &pick);
    if (pick.stitch >= 0 && pick.error) {
        select(pick.stitch);
    } else if (pick.stitch >= 0) {
        selected_ = pick.stitch;  // keeping the warning chosen
        if (pick.look_at) camera_.target = *pick.look_at;
    }

    log_panel(l.log, log_, &ui_->scroll_log);
    status_bar(l.status, status_, document_, stats_);

    // The viewport edits a copy of the selected stitch's box only.
    const io::ProjectStitch* selected = selected_stitch();
    std::optional<Box> box;
    if (selected) box = selected->box;
    ViewportInput in;
    in.doc = &document_;
    in.selected = selected_;
    in.mode = gizmo_mode_;
    in.following = following_;
    in.keep_aspect = !selected || keeps_aspect(ui_->stitch, selected->name);
    in.active = active_gesture_;
    ViewportEdit edit;
    const bool moved =
        viewport_window(l.viewport, in, ui_->viewport, camera_, box ? &*box : nullptr, &edit);
    if (edit.new_gesture) active_gesture_ = Gesture::None;
    if (moved) commit_box(selected_, *box, edit.gesture);
    if (edit.select >= 0) {
        select(edit.select);
        std::string text = "Selected '" + selected_stitch()->name + "'";
        if (edit.candidates > 1)
            text += " (" + std::to_string(edit.candidates) +
                    " boxes under the cursor: Tab selects the next)";
        info(text + ". Drag a handle to move it, or Shift + drag on the model to place it there");
    } else if (edit.place_hint) {
        info("Shift + drag on the model places '" + selected_stitch()->name +
             "' there (a plain click only selects)");
    }
    if (edit.drop_cube) run(Command::DropCube);
}

// Renders the texture view's texture when what it should show changed (ImGui samples it when it
// renders this frame).
void Editor::draw_texture_view() {
    const TextureView& want = ui_->texture_wanted;
    if (document_.loaded() && want.width > 0 &&
        (stats_.restitched || !(want == ui_->texture_drawn) || ui_->texture_name == 0)) {
        ui_->texture_name = renderer_->render_texture_view(want.image, want.uv_min, want.uv_max,
                                                           want.width, want.height, want.wireframe);
        ui_->texture_drawn = want;
    }
}

// Clears the window and draws the model with the texture cubes into the viewport's rectangle.
void Editor::draw_viewport() {
    const ImGuiIO& io = ImGui::GetIO();
    const int fb_w = static_cast<int>(io.DisplaySize.x * io.DisplayFramebufferScale.x);
    const int fb_h = static_cast<int>(io.DisplaySize.y * io.DisplayFramebufferScale.y);
    glViewport(0, 0, fb_w, fb_h);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.11f, 0.11f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!document_.loaded() || viewport_.width <= 0 || viewport_.height <= 0) return;
    const float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
    engine::Viewport gl_vp;
    gl_vp.x = static_cast<int>(static_cast<float>(viewport_.x) * sx);
    gl_vp.width = static_cast<int>(static_cast<float>(viewport_.width) * sx);
    gl_vp.height = static_cast<int>(static_cast<float>(viewport_.height) * sy);
    gl_vp.y = fb_h - static_cast<int>(static_cast<float>(viewport_.y) * sy) - gl_vp.height;
    std::vector<engine::BoxOverlay> boxes;
    const io::Project& p = document_.project();
    for (std::size_t i = 0; i < p.stitches.size(); ++i) {
        if (!p.stitches[i].visible && static_cast<int>(i) != selected_) continue;
        if (view_.boxes == BoxesShown::None ||
            (view_.boxes == BoxesShown::Selected && static_cast<int>(i) != selected_))
            continue;
        engine::BoxOverlay o;
        o.box = p.stitches[i].box;
        o.detail = detail_texture(p.stitches[i]);
        o.selected = static_cast<int>(i) == selected_;
        if (p.stitches[i].options.projection == Projection::Wrap)
            o.outline = document_.stitcher().wrap_outline(o.box);
        boxes.push_back(o);
    }
    engine::OrbitCamera cam = camera_;
    cam.aspect = static_cast<float>(viewport_.width) / static_cast<float>(viewport_.height);
    renderer_->draw(cam, gl_vp, view_.render, boxes);
}

// The file dialog's answer, and the modals' (each asks before something that cannot be undone).
void Editor::modals() {
    std::string path;
    if (ui_->browser.draw(&path)) {
        switch (ui_->browser.purpose()) {
            case FileBrowser::Purpose::OpenFile:
                do_open(path);
                break;
            case FileBrowser::Purpose::AddImage:
                add_stitch_at_view_centre(path);
                break;
            case FileBrowser::Purpose::SaveProject:
                do_save(path);
                break;
            case FileBrowser::Purpose::ExportFolder:
                do_export(path, false);
                break;
            case FileBrowser::Purpose::AddMap:
            case FileBrowser::Purpose::ChooseMask: {
                const bool mask = ui_->browser.purpose() == FileBrowser::Purpose::ChooseMask;
                const std::string e = mask ? document_.set_mask(ui_->map_stitch, path)
                                           : document_.add_map(ui_->map_stitch, path, nullptr);
                if (!e.empty()) error(e);
                break;
            }
        }
    }
    const RecoverAnswer recover = recover_modal(
        ui_->ask_recover, document_.title(), ui_->recovered_when, ui_->recovered.stitches.size());
    if (recover != RecoverAnswer::None) recover_autosave(recover == RecoverAnswer::Recover);
    switch (unsaved_changes_modal(&ui_->ask_unsaved, document_.title())) {
        case UnsavedAnswer::None:
            break;
        case UnsavedAnswer::Save:
            do_save(document_.project_path());
            break;
        case UnsavedAnswer::DontSave:
            if (ui_->pending == Ui::Pending::Quit) quit_confirmed_ = true;
            if (ui_->pending == Ui::Pending::Open) {
                ui_->pending = Ui::Pending::None;
                open(ui_->pending_path);
            }
            break;
        case UnsavedAnswer::Cancel:
            ui_->pending = Ui::Pending::None;
            break;
    }
    switch (source_dir_modal(&ui_->ask_source_dir, ui_->source_dir_message)) {
        case SourceDirAnswer::None:
            break;
        case SourceDirAnswer::Overwrite:
            do_export(ui_->export_folder, true);
            break;
        case SourceDirAnswer::Cancel:
            info("Export cancelled");
            break;
    }
}

void Editor::shortcuts() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) return;
    const bool ctrl = io.KeyCtrl || io.KeySuper;
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (ctrl) {
        if (pressed('Z') && !io.KeyShift) run(Command::Undo);
        if ((pressed('Z') && io.KeyShift) || pressed('Y')) run(Command::Redo);
        if (pressed('S')) run(io.KeyShift ? Command::SaveAs : Command::Save);
        if (pressed('O')) run(Command::OpenFile);
        if (pressed('E')) run(Command::Export);
        if (pressed('I')) run(Command::AddStitch);
        if (pressed('D')) run(Command::DuplicateStitch);
        if (pressed('Q')) run(Command::Quit);
        return;
    }
    if (io.KeyAlt) return;
    if (pressed('W')) gizmo_mode_ = GizmoMode::Translate;
    if (pressed('E')) gizmo_mode_ = GizmoMode::Rotate;
    if (pressed('R')) gizmo_mode_ = GizmoMode::Scale;
    if (pressed('F')) run(Command::FrameModel);
    if (pressed('G')) view_.render.grid = !view_.render.grid;
    if (pressed('Z')) view_.render.wireframe = !view_.render.wireframe;
    if (pressed('L')) view_.render.lit = !view_.render.lit;
    if (pressed('B'))
        view_.boxes = static_cast<BoxesShown>((static_cast<int>(view_.boxes) + 1) % 3);
    if (pressed('C')) run(following_ ? Command::DropCube : Command::StartFollow);
    if (following_ && (pressed(kKeyEnter) || pressed(kKeyKeypadEnter))) run(Command::DropCube);
    if (following_ && pressed(kKeyEscape)) run(Command::CancelFollow);
    if (pressed(kKeyDelete) && !following_) run(Command::DeleteStitch);
}

}  // namespace texstitch::editor
