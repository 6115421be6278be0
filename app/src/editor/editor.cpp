#include "editor/editor.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <imgui_internal.h>  // ImGui::GetItemID: one undo step per widget gesture
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include <glm/gtc/quaternion.hpp>

#include "editor/file_browser.h"
#include "editor/keys.h"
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

ImU32 axis_colour(int axis, bool hot) {
    if (hot) return IM_COL32(255, 220, 60, 255);
    const ImU32 c[3] = {IM_COL32(235, 70, 70, 255), IM_COL32(90, 210, 90, 255),
                        IM_COL32(80, 140, 255, 255)};
    return c[axis];
}

// Euler angles in degrees (glm's X, Y, Z order) for a rotation, choosing of the two equivalent
// triples the one with the smaller X and Z turns, so that a box turned about Y reads (0, 180, 0)
// rather than (180, 0, 180).
glm::vec3 readable_euler(const glm::quat& q) {
    const glm::vec3 a = glm::degrees(glm::eulerAngles(glm::normalize(q)));
    auto wrap = [](float d) {
        while (d > 180.0f) d -= 360.0f;
        while (d <= -180.0f) d += 360.0f;
        return std::abs(d) < 5e-4f ? 0.0f : d;
    };
    const glm::vec3 b(wrap(a.x + 180.0f), wrap(180.0f - a.y), wrap(a.z + 180.0f));
    const glm::vec3 aw(wrap(a.x), wrap(a.y), wrap(a.z));
    return std::abs(b.x) + std::abs(b.z) + 1e-3f < std::abs(aw.x) + std::abs(aw.z) ? b : aw;
}

std::string with_commas(std::size_t n) {
    std::string s = std::to_string(n);
    for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3)
        s.insert(static_cast<std::size_t>(i), ",");
    return s;
}

struct Layout {
    float menu = 0, status = 0, left = 0, right = 0, width = 0, height = 0;
};

// The menu bar on top, the status bar at the bottom, panels left and right, the viewport
// between them. Computed once a frame, from the display size and the font.
Layout compute_layout() {
    const ImGuiIO& io = ImGui::GetIO();
    Layout l;
    l.width = io.DisplaySize.x;
    l.height = io.DisplaySize.y;
    l.menu = ImGui::GetFrameHeight();
    l.status = ImGui::GetFrameHeight() + 4.0f;
    l.left = std::clamp(l.width * 0.22f, 250.0f, 360.0f);
    l.right = std::clamp(l.width * 0.24f, 260.0f, 420.0f);
    if (l.left + l.right > l.width * 0.7f) {
        const float s = l.width * 0.7f / (l.left + l.right);
        l.left *= s;
        l.right *= s;
    }
    // Whole pixels, so that the GL viewport and ImGui's mouse coordinates agree exactly.
    l.menu = std::floor(l.menu);
    l.status = std::floor(l.status);
    l.left = std::floor(l.left);
    l.right = std::floor(l.right);
    return l;
}

}  // namespace

// Interaction state that lives between frames.
struct Editor::Ui {
    FileBrowser browser;
    enum class Drag { None, Orbit, Pan, Dolly, Gizmo, Surface };
    Drag drag = Drag::None;
    glm::vec2 last_mouse{0.0f};
    std::optional<GizmoDrag> gizmo;
    GizmoHandle hot = GizmoHandle::None;
    // Camera-follow: the project before it started (Esc restores it) and the box's size as a
    // fraction of the view.
    io::Project before_follow;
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
    // Which boxes the viewport draws.
    BoxesShown boxes = BoxesShown::All;
    // Per detail path: the renderer's texture id.
    std::map<std::string, int> detail_ids;
    // Keep-aspect per stitch name (UI state, not saved).
    std::map<std::string, bool> keep_aspect;
    // The Euler angles shown for the selected stitch, kept while its rotation is unchanged so
    // that typing a value never jumps to an equivalent triple.
    glm::quat euler_of{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 euler{0.0f};
    // Texture view.
    int texture_image = -1;
    bool texture_auto = true;
    float texture_zoom = 1.0f;
    glm::vec2 texture_centre{0.5f, 0.5f};
    bool texture_wire = true;
    // What the texture view shows this frame, what its texture last got drawn with, and that
    // texture's GL name: it is redrawn only when one of them differs or the texels changed.
    struct TextureView {
        int image = -1;
        glm::vec2 uv_min{0.0f}, uv_max{1.0f};
        int width = 0, height = 0;  // 0: the panel is too small to show it
        bool wireframe = true;
        bool operator==(const TextureView& o) const {
            return image == o.image && uv_min == o.uv_min && uv_max == o.uv_max &&
                   width == o.width && height == o.height && wireframe == o.wireframe;
        }
    };
    TextureView texture_wanted, texture_drawn;
    unsigned texture_name = 0;
    // Warnings: the one whose faces are highlighted (report index, warning index).
    int warn_stitch = -1, warn_index = -1;
    bool highlight_on = true;
    std::vector<FaceRef> highlighted;
    bool scroll_log = false;
    int background = 0;
    Layout layout;  // this frame's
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
    status_ = text;
    ui_->scroll_log = true;
}
void Editor::warn(const std::string& text) {
    log_.push_back({LogEntry::Level::Warning, text});
    status_ = "Warning: " + text;
    ui_->scroll_log = true;
}
void Editor::error(const std::string& text) {
    log_.push_back({LogEntry::Level::Error, text});
    status_ = "Error: " + text;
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
    ui_->texture_drawn = Ui::TextureView{};  // new textures: the texture view is redrawn
    ui_->highlighted.clear();
    renderer_->set_highlight({});
    ui_->texture_image = -1;
    ui_->texture_auto = true;
    ui_->texture_zoom = 1.0f;
    ui_->texture_centre = glm::vec2(0.5f);
    ui_->warn_stitch = ui_->warn_index = -1;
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
    ui_->warn_stitch = ui_->warn_index = -1;
    if (ui_->texture_auto) ui_->texture_image = -1;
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
    const bool dragging = ui_->drag == Ui::Drag::Gizmo || ui_->drag == Ui::Drag::Surface ||
                          following_ ||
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
    if (ui_->highlight_on) {
        for (std::size_t r = 0; r < report.stitches.size(); ++r) {
            const bool chosen_stitch = ui_->warn_stitch >= 0
                                           ? static_cast<int>(r) == ui_->warn_stitch
                                           : (r < owners.size() && owners[r] == selected_);
            if (!chosen_stitch) continue;
            const std::vector<Warning>& ws = report.stitches[r].warnings;
            for (std::size_t w = 0; w < ws.size(); ++w) {
                if (ui_->warn_index >= 0 && static_cast<int>(w) != ui_->warn_index) continue;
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
    ui_->boxes = shown;
}

BoxesShown Editor::boxes_shown() const {
    return ui_->boxes;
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
    ui_->before_follow = document_.project();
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
    io::Project p = document_.project();
    Box& box = p.stitches[static_cast<std::size_t>(selected_)].box;
    const GizmoView gv = gizmo_view();
    Box next = follow_camera(box, gv.camera, ui_->follow_fraction);
    // Aim at the surface under the view's centre, when there is one.
    if (const auto hit = surface_at(view_centre())) next.center = hit->point;
    if (next == box) return;
    box = next;
    if (active_gesture_ != Gesture::CameraFollow) ui_->follow_pushed = true;
    commit(std::move(p), Gesture::CameraFollow);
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

// ---------------------------------------------------------------------------------------------
// The frame

void Editor::frame() {
    const auto t0 = Clock::now();
    ImGuiIO& io = ImGui::GetIO();
    if (io.DisplaySize.x <= 0.0f || io.DisplaySize.y <= 0.0f) return;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ui_->layout = compute_layout();
    if (!ImGui::IsAnyItemActive() && ui_->drag == Ui::Drag::None && !following_)
        active_gesture_ = Gesture::None;
    stats_.restitched = false;
    stats_.stitch_ms = stats_.upload_ms = 0.0;
    // Autosave for crash recovery, between drags (not while one is changing the project).
    ui_->since_autosave += io.DeltaTime;
    if (ui_->since_autosave >= kAutosaveSeconds && document_.loaded() && !ui_->ask_recover &&
        ui_->drag == Ui::Drag::None && !following_) {
        ui_->since_autosave = 0.0f;
        const std::string e = document_.autosave();
        if (!e.empty()) warn("Autosave failed: " + e);
    }
    clamp_selection();

    menu_bar();
    layers_panel();
    stitch_panel();
    texture_panel();
    warnings_panel();
    log_panel();
    status_bar();
    viewport_window();
    modals();
    shortcuts();
    update_follow();

    // The live preview: re-stitch what this frame changed and show it in this frame, in the
    // viewport and in the texture view (ImGui samples the view's texture when it renders).
    upload_preview();
    refresh_highlight();
    const Ui::TextureView& want = ui_->texture_wanted;
    if (document_.loaded() && want.width > 0 &&
        (stats_.restitched || !(want == ui_->texture_drawn) || ui_->texture_name == 0)) {
        ui_->texture_name = renderer_->render_texture_view(want.image, want.uv_min, want.uv_max,
                                                           want.width, want.height, want.wireframe);
        ui_->texture_drawn = want;
    }
    ImGui::Render();

    const int fb_w = static_cast<int>(io.DisplaySize.x * io.DisplayFramebufferScale.x);
    const int fb_h = static_cast<int>(io.DisplaySize.y * io.DisplayFramebufferScale.y);
    glViewport(0, 0, fb_w, fb_h);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.11f, 0.11f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (document_.loaded() && viewport_.width > 0 && viewport_.height > 0) {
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
            if (ui_->boxes == BoxesShown::None ||
                (ui_->boxes == BoxesShown::Selected && static_cast<int>(i) != selected_))
                continue;
            engine::BoxOverlay o;
            o.box = p.stitches[i].box;
            o.detail = detail_texture(p.stitches[i]);
            o.selected = static_cast<int>(i) == selected_;
            boxes.push_back(o);
        }
        engine::OrbitCamera cam = camera_;
        cam.aspect = static_cast<float>(viewport_.width) / static_cast<float>(viewport_.height);
        renderer_->draw(cam, gl_vp, view_, boxes);
    }
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glFinish();
    stats_.frame_ms = ms_since(t0);
}

// ---------------------------------------------------------------------------------------------
// Panels

namespace {

constexpr ImGuiWindowFlags kPanel = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                    ImGuiWindowFlags_NoBringToFrontOnFocus;

void place(float x, float y, float w, float h) {
    ImGui::SetNextWindowPos(ImVec2(x, y));
    ImGui::SetNextWindowSize(ImVec2(w, h));
}

bool shortcut_ctrl() {
    return ImGui::GetIO().KeyCtrl || ImGui::GetIO().KeySuper;
}

}  // namespace

void Editor::menu_bar() {
    const bool loaded = document_.loaded();
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open...", "Ctrl+O"))
            ui_->browser.open(FileBrowser::Purpose::OpenFile,
                              loaded ? document_.project().directory : "");
        if (ImGui::MenuItem("Save", "Ctrl+S", false, loaded)) do_save(document_.project_path());
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S", false, loaded)) do_save("");
        ImGui::Separator();
        if (ImGui::MenuItem("Export textures...", "Ctrl+E", false, loaded))
            ui_->browser.open(FileBrowser::Purpose::ExportFolder, document_.project().directory);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        // The panels after the menu bar draw the selected stitch in this same frame.
        if (ImGui::MenuItem("Undo", "Ctrl+Z", false, document_.can_undo())) {
            document_.undo();
            clamp_selection();
        }
        if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, document_.can_redo())) {
            document_.redo();
            clamp_selection();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Add stitch from image...", "Ctrl+I", false, loaded))
            ui_->browser.open(FileBrowser::Purpose::AddImage, document_.project().directory);
        if (ImGui::MenuItem("Duplicate stitch", "Ctrl+D", false, selected_ >= 0))
            duplicate_selected();
        if (ImGui::MenuItem("Delete stitch", "Delete", false, selected_ >= 0)) delete_selected();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        ImGui::MenuItem("Lit (normal maps)", "L", &view_.lit);
        ImGui::MenuItem("Wireframe", "Z", &view_.wireframe);
        ImGui::MenuItem("Grid", "G", &view_.grid);
        if (ImGui::BeginMenu("Boxes")) {
            if (ImGui::MenuItem("All", "B", ui_->boxes == BoxesShown::All))
                ui_->boxes = BoxesShown::All;
            if (ImGui::MenuItem("Selected only", "B", ui_->boxes == BoxesShown::Selected))
                ui_->boxes = BoxesShown::Selected;
            if (ImGui::MenuItem("None (see the result)", "B", ui_->boxes == BoxesShown::None))
                ui_->boxes = BoxesShown::None;
            ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("Background")) {
            const char* names[] = {"Dark grey", "Mid grey", "Light grey", "Black", "White"};
            const glm::vec3 colours[] = {{0.20f, 0.21f, 0.23f},
                                         {0.45f, 0.45f, 0.46f},
                                         {0.75f, 0.75f, 0.76f},
                                         {0.0f, 0.0f, 0.0f},
                                         {1.0f, 1.0f, 1.0f}};
            for (int i = 0; i < 5; ++i) {
                if (ImGui::MenuItem(names[i], nullptr, ui_->background == i)) {
                    ui_->background = i;
                    view_.background = colours[i];
                }
            }
            ImGui::ColorEdit3("Custom", &view_.background.x);
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Frame model", "F", false, loaded)) frame_model();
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
        if (ImGui::RadioButton(m.label, gizmo_mode_ == m.mode)) gizmo_mode_ = m.mode;
        ImGui::SameLine();
    }
    ImGui::Separator();
    bool follow = following_;
    if (selected_ < 0) ImGui::BeginDisabled();
    if (ImGui::Checkbox("Follow camera (C)", &follow)) {
        if (follow)
            start_follow();
        else
            end_follow(true);
    }
    if (selected_ < 0) ImGui::EndDisabled();
    ImGui::EndMainMenuBar();
}

void Editor::layers_panel() {
    const Layout& l = ui_->layout;
    const float h = std::floor((l.height - l.menu - l.status) * 0.34f);
    place(0, l.menu, l.left, h);
    ImGui::Begin("Layers", nullptr, kPanel);
    if (!document_.loaded()) {
        ImGui::TextWrapped("Open a model or project (File > Open, or drop it on the window).");
        ImGui::End();
        return;
    }
    const io::Project& project = document_.project();
    if (ImGui::Button("Add..."))
        ui_->browser.open(FileBrowser::Purpose::AddImage, project.directory);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A new stitch from an image file (Ctrl+I)");
    ImGui::SameLine();
    const bool has = selected_ >= 0;
    if (!has) ImGui::BeginDisabled();
    if (ImGui::Button("Duplicate")) duplicate_selected();
    ImGui::SameLine();
    if (ImGui::Button("Delete")) delete_selected();
    ImGui::SameLine();
    if (ImGui::ArrowButton("##up", ImGuiDir_Up)) move_selected(+1);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Move up the stack (drawn over more)");
    ImGui::SameLine();
    if (ImGui::ArrowButton("##down", ImGuiDir_Down)) move_selected(-1);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Move down the stack");
    if (!has) ImGui::EndDisabled();
    ImGui::TextDisabled("Top of the stack first");
    ImGui::BeginChild("##layers", ImVec2(0, 0), true);
    const std::map<int, std::string>& errors = document_.stitch_errors();
    for (int i = static_cast<int>(project.stitches.size()) - 1; i >= 0; --i) {
        const io::ProjectStitch& s = project.stitches[static_cast<std::size_t>(i)];
        ImGui::PushID(i);
        bool visible = s.visible;
        if (ImGui::Checkbox("##visible", &visible)) {
            io::Project p = project;
            p.stitches[static_cast<std::size_t>(i)].visible = visible;
            commit(std::move(p), Gesture::None);
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip(visible ? "Hide" : "Show");
        ImGui::SameLine();
        const bool bad = errors.count(i) != 0;
        if (bad) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        if (!s.visible) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.55f, 0.55f, 0.55f, 1.0f));
        std::string channels = channel_name(s.options.target);
        for (const io::ProjectMap& m : s.maps)
            channels += std::string(" + ") + map_kind_name(m.kind);
        const std::string label = s.name + "   [" + channels + "]";
        if (ImGui::Selectable(label.c_str(), selected_ == i)) select(i);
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
}

void Editor::stitch_panel() {
    const Layout& l = ui_->layout;
    const float top = l.menu + std::floor((l.height - l.menu - l.status) * 0.34f);
    place(0, top, l.left, l.height - l.status - top);
    ImGui::Begin("Stitch", nullptr, kPanel);
    if (!document_.loaded() || selected_ < 0) {
        ImGui::TextDisabled("Select a stitch in Layers.");
        ImGui::End();
        return;
    }
    io::Project p = document_.project();
    io::ProjectStitch& s = p.stitches[static_cast<std::size_t>(selected_)];
    bool changed = false;
    Gesture gesture = Gesture::None;
    auto track = [&](bool c) {
        if (c) {
            changed = true;
            gesture = widget_gesture(ImGui::GetItemID());
        }
    };
    ImGui::PushItemWidth(-90.0f);
    track(ImGui::InputText("Name", &s.name));
    const ImVec4 red(1, 0.45f, 0.4f, 1);
    const char* blends[kBlendModeCount];
    for (int b = 0; b < kBlendModeCount; ++b)
        blends[b] = blend_mode_name(static_cast<BlendMode>(b));
    // Kinds a map can be: every one but Auto (the stitch's own detail may be Auto).
    const char* kinds[kMapKindCount];
    for (int k = 0; k < kMapKindCount; ++k) kinds[k] = map_kind_name(static_cast<MapKind>(k));
    const auto strength_and_convention = [&](MapKind kind, Channel target, float* strength,
                                             bool* directx) {
        if (kind == MapKind::Height && target == Channel::Normal) {
            track(ImGui::SliderFloat("Strength", strength, 0.0f, 20.0f, "%.2f %%",
                                     ImGuiSliderFlags_Logarithmic));
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("Relief height of white over black, in percent of the box width");
        }
        if (kind == MapKind::Normal) {
            int c = *directx ? 1 : 0;
            const char* conventions[] = {"OpenGL (+Y up)", "DirectX (+Y down)"};
            if (ImGui::Combo("Convention", &c, conventions, 2)) {
                *directx = c == 1;
                track(true);
            }
        }
    };
    if (ImGui::CollapsingHeader("Maps", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::TextWrapped("%s", s.detail.c_str());
        const LoadedDetail& d = document_.detail_of(s);
        if (!d.error.empty()) ImGui::TextColored(red, "%s", d.error.c_str());
        int kind = static_cast<int>(s.options.source);
        if (ImGui::Combo("Holds", &kind, kinds, kMapKindCount)) {
            s.options.source = static_cast<MapKind>(kind);
            if (!map_fits_channel(s.options.source, s.options.target))
                s.options.target = default_channel(s.options.source);
            track(true);
        }
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("What the detail image holds; auto: what its target channel holds");
        int target = static_cast<int>(s.options.target);
        const char* channels[kChannelCount];
        for (int c = 0; c < kChannelCount; ++c) channels[c] = channel_name(static_cast<Channel>(c));
        if (ImGui::Combo("Target", &target, channels, kChannelCount)) {
            s.options.target = static_cast<Channel>(target);
            if (!map_fits_channel(s.options.source, s.options.target))
                s.options.source = MapKind::Auto;
            track(true);
        }
        strength_and_convention(resolve_map_kind(s.options.source, s.options.target),
                                s.options.target, &s.options.bump_strength,
                                &s.options.normal_directx);
        int remove = -1;
        for (std::size_t m = 0; m < s.maps.size(); ++m) {
            io::ProjectMap& map = s.maps[m];
            ImGui::PushID(static_cast<int>(m));
            ImGui::Separator();
            int k = static_cast<int>(map.kind) - 1;
            if (ImGui::Combo("Map", &k, kinds + 1, kMapKindCount - 1)) {
                map.kind = static_cast<MapKind>(k + 1);
                track(true);
            }
            ImGui::SameLine();
            if (ImGui::SmallButton("x")) remove = static_cast<int>(m);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("Remove this map from the stitch");
            ImGui::TextWrapped("%s", map.image.c_str());
            const LoadedDetail& md = document_.image_of(map.image);
            if (!md.error.empty()) ImGui::TextColored(red, "%s", md.error.c_str());
            track(ImGui::SliderFloat("Opacity", &map.opacity, 0.0f, 1.0f, "%.2f"));
            if (map.kind != MapKind::Normal) {
                int b = static_cast<int>(map.blend);
                if (ImGui::Combo("Blend", &b, blends, kBlendModeCount)) {
                    map.blend = static_cast<BlendMode>(b);
                    track(true);
                }
            }
            strength_and_convention(
                map.kind, map.kind == MapKind::Height ? Channel::Normal : default_channel(map.kind),
                &map.strength, &map.directx);
            ImGui::PopID();
        }
        if (remove >= 0) {
            s.maps.erase(s.maps.begin() + remove);
            changed = true;
            gesture = Gesture::None;
        }
        ImGui::Separator();
        if (ImGui::Button("Add map...")) {
            ui_->map_stitch = selected_;
            ui_->browser.open(FileBrowser::Purpose::AddMap, document_.project().directory);
        }
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip(
                "Another map of the same stitch (normal, roughness, ...): same box, mask and "
                "fades");
        ImGui::SameLine();
        if (ImGui::Button("Mask...")) {
            ui_->map_stitch = selected_;
            ui_->browser.open(FileBrowser::Purpose::ChooseMask, document_.project().directory);
        }
        if (!s.mask.empty()) {
            ImGui::SameLine();
            if (ImGui::SmallButton("No mask")) {
                s.mask.clear();
                changed = true;
                gesture = Gesture::None;
            }
            ImGui::TextDisabled("Mask");
            ImGui::SameLine(0, 6);
            ImGui::TextWrapped("%s", s.mask.c_str());
        }
    }

    if (ImGui::CollapsingHeader("Stitch", ImGuiTreeNodeFlags_DefaultOpen)) {
        track(ImGui::SliderFloat("Opacity", &s.options.opacity, 0.0f, 1.0f, "%.2f"));
        int blend = static_cast<int>(s.options.blend);
        if (ImGui::Combo("Blend", &blend, blends, kBlendModeCount)) {
            s.options.blend = static_cast<BlendMode>(blend);
            track(true);
        }
        track(ImGui::Checkbox("Facing only", &s.options.facing));
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Stamp only faces turned towards the front face");
        ImGui::SameLine();
        track(ImGui::Checkbox("Occlusion", &s.options.occlusion));
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Stamp only the first surface along the projection");
        track(
            ImGui::SliderFloat("Fade from", &s.options.angle_fade_start, 0.0f, 180.0f, "%.0f deg"));
        track(ImGui::SliderFloat("Fade to", &s.options.angle_fade_end, 0.0f, 180.0f, "%.0f deg"));
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip(
                "Angle fade between the surface and the projection; off when "
                "'from' >= 'to'");
        track(ImGui::SliderFloat("Depth fade", &s.options.depth_fade, 0.0f, 1.0f, "%.2f"));
        bool fill = s.options.padding == kPaddingFill;
        int padding = fill ? 16 : s.options.padding;
        if (fill) ImGui::BeginDisabled();
        if (ImGui::SliderInt("Padding", &padding, 0, 64, "%d texels")) {
            s.options.padding = padding;
            track(true);
        }
        if (fill) ImGui::EndDisabled();
        if (ImGui::Checkbox("Fill the gutter", &fill)) {
            s.options.padding = fill ? kPaddingFill : 16;
            track(true);
        }
    }
    if (ImGui::CollapsingHeader("Box", ImGuiTreeNodeFlags_DefaultOpen)) {
        const glm::vec3 extent = renderer_->bounds_max() - renderer_->bounds_min();
        const float speed = std::max(glm::length(extent), 1e-3f) * 0.002f;
        track(ImGui::DragFloat3("Centre", &s.box.center.x, speed, 0.0f, 0.0f, "%.4g"));
        if (ui_->euler_of != s.box.rotation) {
            ui_->euler = readable_euler(s.box.rotation);
            ui_->euler_of = s.box.rotation;
        }
        glm::vec3 euler = ui_->euler;
        if (ImGui::DragFloat3("Rotation", &euler.x, 0.5f, 0.0f, 0.0f, "%.1f deg")) {
            ui_->euler = euler;
            s.box.rotation = glm::normalize(glm::quat(glm::radians(euler)));
            ui_->euler_of = s.box.rotation;
            track(true);
        }
        bool& keep = ui_->keep_aspect.try_emplace(s.name, true).first->second;
        glm::vec3 size = s.box.size;
        if (ImGui::DragFloat3("Size", &size.x, speed, 1e-6f, 1e6f, "%.4g")) {
            if (keep && size.x != s.box.size.x && s.box.size.x > 0.0f) {
                size.y = s.box.size.y * size.x / s.box.size.x;
            } else if (keep && size.y != s.box.size.y && s.box.size.y > 0.0f) {
                size.x = s.box.size.x * size.y / s.box.size.y;
            }
            s.box.size = size;
            track(true);
        }
        ImGui::Checkbox("Keep aspect", &keep);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Width and height change together");
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
        ImGui::TextWrapped(
            "Drag on the model to place the box; W, E, R switch the handles; C "
            "makes it follow the camera.");
        ImGui::PopStyleColor();
    }
    ImGui::PopItemWidth();
    // What the stitch did.
    if (ImGui::CollapsingHeader("Result", ImGuiTreeNodeFlags_DefaultOpen)) {
        const auto err = document_.stitch_errors().find(selected_);
        if (err != document_.stitch_errors().end()) {
            ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "Not applied: %s", err->second.c_str());
        } else if (const StitchReport* r = document_.report_of(selected_)) {
            ImGui::Text("%s faces in the box, %s facing", with_commas(r->faces_selected).c_str(),
                        with_commas(r->faces_facing).c_str());
            ImGui::Text("%s texels written", with_commas(r->texels_written).c_str());
        } else {
            ImGui::TextDisabled("Hidden: not stitched.");
        }
    }
    ImGui::End();
    if (changed) commit(std::move(p), gesture);
}

void Editor::texture_panel() {
    const Layout& l = ui_->layout;
    const float avail = l.height - l.menu - l.status;
    const float h = std::floor(avail * 0.5f);
    place(l.width - l.right, l.menu, l.right, h);
    ImGui::Begin("Texture", nullptr, kPanel);
    if (!document_.loaded()) {
        ui_->texture_wanted = Ui::TextureView{};
        ImGui::End();
        return;
    }
    const io::Model& model = document_.model();
    // Follow the selected stitch's target texture unless the artist picked one.
    if (ui_->texture_auto || ui_->texture_image < 0) {
        int image = -1;
        if (const StitchReport* r = document_.report_of(selected_)) {
            for (const ImageReport& ir : r->images)
                if (ir.texels_written > 0) {
                    image = ir.image;
                    break;
                }
        }
        if (image < 0 && selected_ >= 0) {
            const Channel c =
                document_.project().stitches[static_cast<std::size_t>(selected_)].options.target;
            for (const Material& m : document_.scene().materials)
                if (m.channels[static_cast<int>(c)].image >= 0) {
                    image = m.channels[static_cast<int>(c)].image;
                    break;
                }
        }
        if (image < 0)
            for (std::size_t i = 0; i < model.images.size(); ++i)
                if (model.images[i].used) {
                    image = static_cast<int>(i);
                    break;
                }
        if (image != ui_->texture_image && image >= 0) ui_->texture_image = image;
    }
    const std::string current =
        ui_->texture_image >= 0 && ui_->texture_image < static_cast<int>(model.images.size())
            ? model.images[static_cast<std::size_t>(ui_->texture_image)].name
            : std::string("(none)");
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Wireframe  Fit").x - 60.0f);
    if (ImGui::BeginCombo("##image", current.c_str())) {
        if (ImGui::Selectable("Follow the selected stitch", ui_->texture_auto))
            ui_->texture_auto = true;
        for (std::size_t i = 0; i < model.images.size(); ++i) {
            if (!model.images[i].used) continue;
            const ImageSize sz = document_.scene().image_sizes[i];
            const std::string label = model.images[i].name + "  (" + std::to_string(sz.width) +
                                      " x " + std::to_string(sz.height) + ")";
            if (ImGui::Selectable(label.c_str(), static_cast<int>(i) == ui_->texture_image)) {
                ui_->texture_image = static_cast<int>(i);
                ui_->texture_auto = false;
            }
        }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::Checkbox("Wireframe", &ui_->texture_wire);
    ImGui::SameLine();
    if (ImGui::SmallButton("Fit")) {
        ui_->texture_zoom = 1.0f;
        ui_->texture_centre = glm::vec2(0.5f);
    }
    const ImVec2 size = ImGui::GetContentRegionAvail();
    const float fb = ImGui::GetIO().DisplayFramebufferScale.x;
    Ui::TextureView& want = ui_->texture_wanted;
    want = Ui::TextureView{};
    if (size.x > 4 && size.y > 4) {
        const float aspect = size.x / std::max(size.y - 2.0f, 1.0f);
        const glm::vec2 extent(0.5f / ui_->texture_zoom * std::max(aspect, 1.0f),
                               0.5f / ui_->texture_zoom * std::max(1.0f / aspect, 1.0f));
        want.image = ui_->texture_image;
        want.uv_min = ui_->texture_centre - extent;
        want.uv_max = ui_->texture_centre + extent;
        want.width = std::max(1, static_cast<int>(size.x * fb));
        want.height = std::max(1, static_cast<int>((size.y - 2.0f) * fb));
        want.wireframe = ui_->texture_wire;
        const unsigned tex = ui_->texture_name;  // (re)drawn at the end of the frame
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(tex)),
                     ImVec2(size.x, size.y - 2.0f));
        if (ImGui::IsItemHovered()) {
            ImGuiIO& io = ImGui::GetIO();
            const glm::vec2 rel((io.MousePos.x - origin.x) / size.x,
                                (io.MousePos.y - origin.y) / (size.y - 2.0f));
            const glm::vec2 uv = ui_->texture_centre - extent + 2.0f * extent * rel;
            if (io.MouseWheel != 0.0f) {
                const float f = std::pow(1.25f, io.MouseWheel);
                ui_->texture_zoom = std::clamp(ui_->texture_zoom * f, 0.25f, 64.0f);
                ui_->texture_centre = uv + (ui_->texture_centre - uv) / f;  // zoom about the cursor
            }
            if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) ||
                ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
                ui_->texture_centre -=
                    glm::vec2(io.MouseDelta.x / size.x, io.MouseDelta.y / (size.y - 2.0f)) * 2.0f *
                    extent;
            }
            const ImageSize sz =
                ui_->texture_image >= 0
                    ? document_.scene().image_sizes[static_cast<std::size_t>(ui_->texture_image)]
                    : ImageSize{};
            ImGui::SetTooltip(
                "uv %.3f, %.3f   texel %d, %d\nwheel zooms, middle or right drag "
                "pans",
                static_cast<double>(uv.x), static_cast<double>(uv.y),
                static_cast<int>(std::floor(uv.x * sz.width)),
                static_cast<int>(std::floor(uv.y * sz.height)));
        }
    }
    ImGui::End();
}

void Editor::warnings_panel() {
    const Layout& l = ui_->layout;
    const float avail = l.height - l.menu - l.status;
    const float top = l.menu + std::floor(avail * 0.5f);
    const float h = std::floor(avail * 0.25f);
    place(l.width - l.right, top, l.right, h);
    const StackReport& report = document_.report();
    std::size_t count = document_.stitch_errors().size();
    for (const StitchReport& r : report.stitches) count += r.warnings.size();
    const std::string title = "Warnings (" + std::to_string(count) + ")###Warnings";
    ImGui::Begin(title.c_str(), nullptr, kPanel);
    if (document_.loaded()) {
        ImGui::Checkbox("Highlight affected faces", &ui_->highlight_on);
        const io::Project& p = document_.project();
        for (const auto& [i, e] : document_.stitch_errors()) {
            ImGui::PushID(i + 100000);
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
            const std::string label = p.stitches[static_cast<std::size_t>(i)].name + ": " + e;
            if (ImGui::Selectable(label.c_str(), false)) select(i);
            ImGui::PopStyleColor();
            ImGui::PopID();
        }
        const std::vector<int>& owners = document_.report_stitches();
        for (std::size_t r = 0; r < report.stitches.size(); ++r) {
            const std::vector<Warning>& ws = report.stitches[r].warnings;
            for (std::size_t w = 0; w < ws.size(); ++w) {
                ImGui::PushID(static_cast<int>(r * 1000 + w));
                const int owner = owners[r];
                const std::string label =
                    p.stitches[static_cast<std::size_t>(owner)].name + ": " + ws[w].message;
                const bool chosen = ui_->warn_stitch == static_cast<int>(r) &&
                                    ui_->warn_index == static_cast<int>(w);
                // A selectable as tall as the wrapped message, with the message drawn over it.
                const float wrap = ImGui::GetContentRegionAvail().x;
                const ImVec2 ts = ImGui::CalcTextSize(label.c_str(), nullptr, false, wrap);
                const ImVec2 at = ImGui::GetCursorScreenPos();
                if (ImGui::Selectable("##warning", chosen, 0, ImVec2(0, ts.y))) {
                    selected_ = owner;
                    ui_->warn_stitch = static_cast<int>(r);
                    ui_->warn_index = static_cast<int>(w);
                    if (ws[w].face_count > 0) camera_.target = ws[w].where;  // look there
                }
                ImGui::GetWindowDrawList()->AddText(nullptr, 0.0f, at, IM_COL32(255, 205, 90, 255),
                                                    label.c_str(), nullptr, wrap);
                ImGui::PopID();
            }
        }
        if (count == 0) ImGui::TextDisabled("No warnings.");
    }
    ImGui::End();
}

void Editor::log_panel() {
    const Layout& l = ui_->layout;
    const float avail = l.height - l.menu - l.status;
    const float top = l.menu + std::floor(avail * 0.5f) + std::floor(avail * 0.25f);
    place(l.width - l.right, top, l.right, l.height - l.status - top);
    ImGui::Begin("Log", nullptr, kPanel);
    for (const LogEntry& e : log_) {
        const ImVec4 c = e.level == LogEntry::Level::Error     ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
                         : e.level == LogEntry::Level::Warning ? ImVec4(1.0f, 0.8f, 0.35f, 1.0f)
                                                               : ImVec4(0.8f, 0.8f, 0.8f, 1.0f);
        ImGui::PushStyleColor(ImGuiCol_Text, c);
        ImGui::TextWrapped("%s", e.text.c_str());
        ImGui::PopStyleColor();
    }
    if (ui_->scroll_log) {
        ImGui::SetScrollHereY(1.0f);
        ui_->scroll_log = false;
    }
    ImGui::End();
}

void Editor::status_bar() {
    const Layout& l = ui_->layout;
    place(0, l.height - l.status, l.width, l.status);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
    ImGui::Begin("##status", nullptr,
                 kPanel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    std::string right;
    if (document_.loaded()) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "%s triangles  |  %zu stitches  |  stitch %.1f ms  |  "
                      "frame %.1f ms",
                      with_commas(document_.stitcher().triangle_count()).c_str(),
                      document_.project().stitches.size(), document_.last_stitch_ms(),
                      stats_.frame_ms);
        right = buf;
    }
    const float rw = ImGui::CalcTextSize(right.c_str()).x;
    const bool is_error = status_.rfind("Error", 0) == 0;
    ImGui::PushClipRect(ImGui::GetCursorScreenPos(),
                        ImVec2(ImGui::GetCursorScreenPos().x + l.width - rw - 40.0f,
                               ImGui::GetCursorScreenPos().y + l.status),
                        true);
    if (is_error) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextUnformatted(status_.empty() ? "Ready" : status_.c_str());
    if (is_error) ImGui::PopStyleColor();
    ImGui::PopClipRect();
    ImGui::SameLine(l.width - rw - 16.0f);
    ImGui::TextDisabled("%s", right.c_str());
    ImGui::End();
    ImGui::PopStyleVar();
}

void Editor::viewport_window() {
    const Layout& l = ui_->layout;
    viewport_.x = static_cast<int>(l.left);
    viewport_.y = static_cast<int>(l.menu);
    viewport_.width = std::max(1, static_cast<int>(l.width - l.right - l.left));
    viewport_.height = std::max(1, static_cast<int>(l.height - l.status - l.menu));
    place(l.left, l.menu, static_cast<float>(viewport_.width),
          static_cast<float>(viewport_.height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("##viewport", nullptr,
                 kPanel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBackground |
                     ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    ImGui::PopStyleVar();
    const ImVec2 origin(l.left, l.menu);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    ImGui::SetCursorScreenPos(origin);
    ImGui::InvisibleButton(
        "##view", ImVec2(static_cast<float>(viewport_.width), static_cast<float>(viewport_.height)),
        ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle |
            ImGuiButtonFlags_MouseButtonRight);
    const bool hovered = ImGui::IsItemHovered();
    const bool active = ImGui::IsItemActive();
    ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse(io.MousePos.x - origin.x, io.MousePos.y - origin.y);
    if (!document_.loaded()) {
        const char* hint =
            "Drop a model (.gltf, .glb, .obj) or a project (.json) here,\nor use "
            "File > Open.";
        const ImVec2 ts = ImGui::CalcTextSize(hint);
        draw->AddText(ImVec2(origin.x + (static_cast<float>(viewport_.width) - ts.x) * 0.5f,
                             origin.y + (static_cast<float>(viewport_.height) - ts.y) * 0.5f),
                      IM_COL32(200, 200, 200, 255), hint);
        ImGui::End();
        return;
    }
    const GizmoView gv = gizmo_view();
    io::Project project = document_.project();
    io::ProjectStitch* sel =
        selected_ >= 0 ? &project.stitches[static_cast<std::size_t>(selected_)] : nullptr;
    const bool keep_aspect =
        sel ? ui_->keep_aspect.try_emplace(sel->name, true).first->second : true;

    // Navigation and placing.
    if (hovered && io.MouseWheel != 0.0f) camera_.zoom(std::pow(0.9f, io.MouseWheel));
    if (hovered && ui_->drag == Ui::Drag::None) {
        ui_->hot =
            sel && !following_ ? gizmo_hit(gizmo_mode_, sel->box, gv, mouse) : GizmoHandle::None;
        if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
            ui_->drag = (io.KeyShift || io.KeyAlt) ? Ui::Drag::Pan : Ui::Drag::Orbit;
        } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) && io.KeyAlt) {
            ui_->drag = Ui::Drag::Dolly;
        } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
            if (io.KeyAlt) {
                ui_->drag = Ui::Drag::Orbit;
            } else if (following_) {
                end_follow(true);
            } else if (sel && ui_->hot != GizmoHandle::None) {
                ui_->gizmo.emplace(gizmo_mode_, ui_->hot, sel->box, gv, mouse, keep_aspect);
                ui_->drag = Ui::Drag::Gizmo;
                active_gesture_ = Gesture::None;
            } else if (sel) {
                ui_->drag = Ui::Drag::Surface;
                active_gesture_ = Gesture::None;
            }
        }
        ui_->last_mouse = mouse;
    }
    if (ui_->drag != Ui::Drag::None) {
        const glm::vec2 delta = mouse - ui_->last_mouse;
        const float vh = static_cast<float>(viewport_.height);
        switch (ui_->drag) {
            case Ui::Drag::Orbit:
                camera_.orbit(-delta.x * 0.008f, delta.y * 0.008f);
                break;
            case Ui::Drag::Pan:
                camera_.pan(-delta.x / vh, delta.y / vh);
                break;
            case Ui::Drag::Dolly:
                camera_.zoom(std::pow(1.01f, -delta.x - delta.y));
                break;
            case Ui::Drag::Gizmo:
                if (sel && ui_->gizmo) {
                    const Box next = ui_->gizmo->update(mouse);
                    if (next != sel->box) {
                        sel->box = next;
                        commit(project, Gesture::HandleDrag);
                    }
                }
                break;
            case Ui::Drag::Surface:
                if (sel && (delta != glm::vec2(0.0f) || active_gesture_ == Gesture::None)) {
                    if (const auto hit = surface_at(mouse)) {
                        sel->box = place_on_surface(sel->box, *hit);
                        commit(project, Gesture::SurfaceDrag);
                    }
                }
                break;
            case Ui::Drag::None:
                break;
        }
        ui_->last_mouse = mouse;
        const bool any_down = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2];
        if (!any_down || (!active && !any_down)) {
            ui_->drag = Ui::Drag::None;
            ui_->gizmo.reset();
        }
    }

    // The gizmo of the selected stitch.
    if (sel && !following_) {
        const Box& box = document_.project().stitches[static_cast<std::size_t>(selected_)].box;
        if (const auto g = gizmo_geometry(gizmo_mode_, box, gv)) {
            const ImVec2 o = origin;
            auto P = [&](glm::vec2 p) { return ImVec2(o.x + p.x, o.y + p.y); };
            const GizmoHandle active_handle = ui_->gizmo ? ui_->gizmo->handle() : ui_->hot;
            for (int a = 0; a < 3; ++a) {
                const bool hot = active_handle == axis_handle(a);
                const ImU32 c = axis_colour(a, hot);
                if (gizmo_mode_ == GizmoMode::Rotate) {
                    const std::vector<glm::vec2>& ring = g->rings[static_cast<std::size_t>(a)];
                    for (std::size_t k = 1; k < ring.size(); ++k)
                        draw->AddLine(P(ring[k - 1]), P(ring[k]), c, hot ? 3.0f : 2.0f);
                } else if (g->visible[static_cast<std::size_t>(a)]) {
                    const glm::vec2 e = g->ends[static_cast<std::size_t>(a)];
                    draw->AddLine(P(g->centre), P(e), c, hot ? 3.5f : 2.5f);
                    if (gizmo_mode_ == GizmoMode::Translate) {
                        const glm::vec2 dir = glm::normalize(e - g->centre + glm::vec2(1e-6f));
                        const glm::vec2 n(-dir.y, dir.x);
                        draw->AddTriangleFilled(P(e + dir * 12.0f), P(e + n * 5.0f),
                                                P(e - n * 5.0f), c);
                    } else {
                        draw->AddRectFilled(P(e - glm::vec2(5.0f)), P(e + glm::vec2(5.0f)), c);
                    }
                    const char* names[3] = {"X", "Y", "Z"};
                    draw->AddText(P(e + glm::vec2(8.0f, -8.0f)), c, names[a]);
                }
            }
            if (gizmo_mode_ != GizmoMode::Rotate) {
                const bool hot = active_handle == GizmoHandle::Centre;
                draw->AddCircleFilled(
                    P(g->centre), 6.0f,
                    hot ? IM_COL32(255, 220, 60, 255) : IM_COL32(230, 230, 230, 220));
            }
        }
    }
    // Warnings of the selected stitch, where the artist is looking.
    {
        float y = origin.y + 8.0f;
        const float x = origin.x + 10.0f;
        auto line = [&](ImU32 colour, const std::string& text) {
            const float wrap = static_cast<float>(viewport_.width) - 20.0f;
            const ImVec2 ts = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap);
            draw->AddRectFilled(ImVec2(x - 4, y - 2), ImVec2(x + ts.x + 4, y + ts.y + 2),
                                IM_COL32(20, 20, 22, 190), 3.0f);
            draw->AddText(nullptr, 0.0f, ImVec2(x, y), colour, text.c_str(), nullptr, wrap);
            y += ts.y + 6.0f;
        };
        if (following_)
            line(IM_COL32(120, 200, 255, 255),
                 "Camera-follow: orbit to aim, click / C / Enter to drop, Esc to cancel");
        if (selected_ >= 0) {
            const auto err = document_.stitch_errors().find(selected_);
            if (err != document_.stitch_errors().end())
                line(IM_COL32(255, 115, 100, 255), "Not applied: " + err->second);
            if (const StitchReport* r = document_.report_of(selected_))
                for (const Warning& w : r->warnings)
                    line(IM_COL32(255, 205, 90, 255), "! " + w.message);
        }
    }
    ImGui::End();
}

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
    if (ui_->ask_recover && !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup("Recover unsaved work?");
    }
    {
        const ImGuiViewport* v = ImGui::GetMainViewport();
        ImGui::SetNextWindowPos(ImVec2(v->Pos.x + v->Size.x * 0.5f, v->Pos.y + v->Size.y * 0.5f),
                                ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    }
    if (ImGui::BeginPopupModal("Recover unsaved work?", nullptr,
                               ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::PushTextWrapPos(520.0f);
        ImGui::Text("texstitch did not close cleanly while %s had unsaved changes.",
                    document_.title().c_str());
        ImGui::Text("The work autosaved at %s (%zu stitches) can be recovered.",
                    ui_->recovered_when.c_str(), ui_->recovered.stitches.size());
        ImGui::PopTextWrapPos();
        ImGui::Spacing();
        if (ImGui::Button("Recover", ImVec2(120, 0))) {
            ImGui::CloseCurrentPopup();
            recover_autosave(true);
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard", ImVec2(120, 0))) {
            ImGui::CloseCurrentPopup();
            recover_autosave(false);
        }
        ImGui::EndPopup();
    }
    if (ui_->ask_unsaved) {
        ImGui::OpenPopup("Unsaved changes");
        ui_->ask_unsaved = false;
    }
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const ImVec2 centre(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.5f);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("Save the changes to %s first?", document_.title().c_str());
        ImGui::Spacing();
        if (ImGui::Button("Save", ImVec2(120, 0))) {
            ImGui::CloseCurrentPopup();
            do_save(document_.project_path());
        }
        ImGui::SameLine();
        if (ImGui::Button("Don't save", ImVec2(120, 0))) {
            ImGui::CloseCurrentPopup();
            if (ui_->pending == Ui::Pending::Quit) quit_confirmed_ = true;
            if (ui_->pending == Ui::Pending::Open) {
                ui_->pending = Ui::Pending::None;
                open(ui_->pending_path);
            }
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(120, 0)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            ImGui::CloseCurrentPopup();
            ui_->pending = Ui::Pending::None;
        }
        ImGui::EndPopup();
    }
    if (ui_->ask_source_dir) {
        ImGui::OpenPopup("Write into the sources' folder?");
        ui_->ask_source_dir = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Write into the sources' folder?", nullptr,
                               ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::PushTextWrapPos(520.0f);
        ImGui::TextUnformatted(ui_->source_dir_message.c_str());
        ImGui::TextUnformatted(
            "Writing there replaces the model's own texture files. The "
            "originals cannot be recovered from texstitch.");
        ImGui::PopTextWrapPos();
        if (ImGui::Button("Overwrite the sources", ImVec2(200, 0))) {
            ImGui::CloseCurrentPopup();
            do_export(ui_->export_folder, true);
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(120, 0)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            ImGui::CloseCurrentPopup();
            info("Export cancelled");
        }
        ImGui::EndPopup();
    }
}

void Editor::shortcuts() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) return;
    const bool ctrl = shortcut_ctrl();
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    const bool loaded = document_.loaded();
    if (ctrl) {
        if (pressed('Z') && !io.KeyShift) document_.undo();
        if ((pressed('Z') && io.KeyShift) || pressed('Y')) document_.redo();
        if (pressed('S') && loaded) do_save(io.KeyShift ? "" : document_.project_path());
        if (pressed('O'))
            ui_->browser.open(FileBrowser::Purpose::OpenFile,
                              loaded ? document_.project().directory : "");
        if (pressed('E') && loaded)
            ui_->browser.open(FileBrowser::Purpose::ExportFolder, document_.project().directory);
        if (pressed('I') && loaded)
            ui_->browser.open(FileBrowser::Purpose::AddImage, document_.project().directory);
        if (pressed('D')) duplicate_selected();
        if (pressed('Q')) request_quit();
        return;
    }
    if (io.KeyAlt) return;
    if (pressed('W')) gizmo_mode_ = GizmoMode::Translate;
    if (pressed('E')) gizmo_mode_ = GizmoMode::Rotate;
    if (pressed('R')) gizmo_mode_ = GizmoMode::Scale;
    if (pressed('F')) frame_model();
    if (pressed('G')) view_.grid = !view_.grid;
    if (pressed('Z')) view_.wireframe = !view_.wireframe;
    if (pressed('L')) view_.lit = !view_.lit;
    if (pressed('B')) ui_->boxes = static_cast<BoxesShown>((static_cast<int>(ui_->boxes) + 1) % 3);
    if (pressed('C')) {
        if (following_)
            end_follow(true);
        else
            start_follow();
    }
    if (following_ && (pressed(kKeyEnter) || pressed(kKeyKeypadEnter))) end_follow(true);
    if (following_ && pressed(kKeyEscape)) end_follow(false);
    if (pressed(kKeyDelete) && !following_) delete_selected();
}

}  // namespace texstitch::editor
