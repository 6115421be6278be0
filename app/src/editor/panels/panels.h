// texstitch editor: the window's panels. Each is a free function in its own file, in Dear ImGui's
// widget convention: it draws one window from what it is given, edits in place only the plain
// state it is handed (a stitch, the view options, its own UI state), and returns whether the
// artist changed it. None of them touches the document or the renderer: what they ask for
// (an edit with its Gesture, a Command) goes back to Editor::frame, which commits and runs it.
// editor.cpp lists them in the order the frame draws them.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "editor/actions.h"
#include "editor/document.h"
#include "editor/gizmo.h"
#include "editor/view_options.h"
#include "texstitch/engine/camera.h"

namespace texstitch::editor {

struct LogEntry {
    enum class Level { Info, Warning, Error };
    Level level = Level::Info;
    std::string text;
};

// Timings of the latest frame, in milliseconds.
struct FrameStats {
    double frame_ms = 0.0;   // the whole frame: UI, stitch, upload and GL drawing (with glFinish)
    double stitch_ms = 0.0;  // the incremental re-stitch, when one ran
    double upload_ms = 0.0;  // texel conversion and glTexSubImage2D of the changed rects
    bool restitched = false;
    bool draft = false;  // the re-stitch was the reduced-resolution draft of a drag
};

// A window's place in the main window, in ImGui's pixels (y down).
struct PanelRect {
    float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
};

// The fixed layout (no docking in Debian's ImGui 1.86): the menu bar on top, the status bar at
// the bottom, Layers over Stitch on the left, Texture over Warnings over Log on the right, the
// viewport between them. In whole pixels, so that the GL viewport and ImGui's mouse coordinates
// agree exactly.
struct Layout {
    PanelRect layers, stitch, texture, warnings, log, status;
    PanelRect viewport;  // its width and height are whole and at least 1
};

// This frame's layout, from ImGui's display size and font. Needs a frame begun (ImGui::NewFrame).
Layout compute_layout();

// --- menu_bar.cpp ---------------------------------------------------------------------------

// What the menu bar shows but does not edit.
struct MenuBarState {
    bool loaded = false;
    bool can_undo = false, can_redo = false;
    bool has_selection = false;
    bool following = false;  // camera-follow is on
};

// The main menu bar: File, Edit and View menus, then the handle modes and camera-follow. Edits
// `view` and `mode` in place and returns true when it changed either; a chosen menu item or a
// click on camera-follow sets *command (else Command::None).
bool menu_bar(ViewOptions& view, GizmoMode& mode, const MenuBarState& state, Command* command);

// --- layers_panel.cpp -----------------------------------------------------------------------

// The stack of stitches, top of the stack first, `selected` highlighted: a show/hide box and a
// selectable name each (red, with the reason on hover, when the stitch cannot be applied), and
// buttons for the commands that add, duplicate, delete and reorder (*command, else
// Command::None). A click on a name sets *clicked to that stitch, a click on a show/hide box sets
// *toggled (the editor turns its visibility); each is -1 otherwise. Returns true on either click.
bool layers_panel(const PanelRect& where, const Document& doc, int selected, int* clicked,
                  int* toggled, Command* command);

// --- stitch_panel.cpp -----------------------------------------------------------------------

// UI state of the Stitch panel that lives between frames and is never saved.
struct StitchPanelState {
    // Per stitch name: width and height change together (default on).
    std::map<std::string, bool> keep_aspect;
    // The Euler angles shown, kept while the rotation they were made for is unchanged, so that
    // typing a value never jumps to an equivalent triple.
    glm::quat euler_of{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 euler{0.0f};
    // The model's extent (the size of its bounds, scene units): sets the drag speed of the
    // centre and size fields. The editor sets it when a model opens.
    glm::vec3 model_extent{0.0f};
};

// Whether width and height of the named stitch change together (ui.keep_aspect, default on).
bool keeps_aspect(const StitchPanelState& ui, const std::string& stitch_name);

// The stitch that is selected, stitch `index` of doc's project (nullptr: none is, and the panel
// says how to select one): its name, its maps and mask, its options, its box, and what the last
// exact stitch did with it. Edits *stitch in place and returns true when the artist changed it;
// *gesture is then what the edit is part of. "Add map..." and "Mask..." set *command (else
// Command::None).
bool stitch_panel(const PanelRect& where, io::ProjectStitch* stitch, int index, const Document& doc,
                  StitchPanelState& ui, Gesture* gesture, Command* command);

// --- texture_panel.cpp ----------------------------------------------------------------------

// The texture view's state between frames.
struct TextureViewState {
    int image = -1;      // the image shown, -1 until one is chosen
    bool follow = true;  // follow the selected stitch's target texture (else the artist's pick)
    float zoom = 1.0f;   // 1: the whole texture fits
    glm::vec2 centre{0.5f, 0.5f};  // uv at the view's centre
    bool wireframe = true;         // the UV wireframe over the texture
};

// What the texture view wants drawn this frame (Renderer::render_texture_view's arguments).
struct TextureView {
    int image = -1;
    glm::vec2 uv_min{0.0f}, uv_max{1.0f};
    int width = 0, height = 0;  // framebuffer pixels; 0: the panel is too small to show it
    bool wireframe = true;
    bool operator==(const TextureView& o) const {
        return image == o.image && uv_min == o.uv_min && uv_max == o.uv_max && width == o.width &&
               height == o.height && wireframe == o.wireframe;
    }
};

// The Texture panel: a texture of the model (the selected stitch's target unless the artist
// picked one) with the stitched result and the UV wireframe, zoomed with the wheel about the
// cursor and panned with the middle or right button. Shows the GL texture `texture_name` (drawn
// by the editor after the panels, from *wanted), and sets *wanted to what it should hold.
// Returns true when the artist changed the view.
bool texture_panel(const PanelRect& where, const Document& doc, int selected, unsigned texture_name,
                   TextureViewState& ui, TextureView* wanted);

// --- warnings_panel.cpp ---------------------------------------------------------------------

// A warning of the latest report: doc.report().stitches[report].warnings[warning]; -1 for none.
struct WarningRef {
    int report = -1, warning = -1;
};

struct WarningsPanelState {
    bool highlight = true;  // the faces that share stamped texels glow on the model
    WarningRef chosen;      // the warning last clicked, whose faces are highlighted
};

// A click in the Warnings panel.
struct WarningPick {
    int stitch = -1;     // the stitch clicked on (-1: no click)
    bool error = false;  // on its error rather than one of its warnings (then ui.chosen)
    std::optional<glm::vec3> look_at;  // the warning's faces, scene space, for the view to face
};

// Every stitch's errors and warnings, with the highlight switch. A click on a warning makes it
// ui.chosen; a click on any entry sets *pick. Returns true when ui changed.
bool warnings_panel(const PanelRect& where, const Document& doc, WarningsPanelState& ui,
                    WarningPick* pick);

// --- log_panel.cpp and status_bar.cpp -------------------------------------------------------

// Every message of the session, errors in red. Scrolls to the end when *scroll_to_end, and
// clears it.
void log_panel(const PanelRect& where, const std::vector<LogEntry>& log, bool* scroll_to_end);

// The latest message on the left (red for an error, "Ready" when there is none), and on the right
// the document's triangles and stitches, the last re-stitch's and the last frame's time.
void status_bar(const PanelRect& where, const LogEntry& status, const Document& doc,
                const FrameStats& stats);

// --- viewport_window.cpp --------------------------------------------------------------------

// The viewport's interaction state between frames.
struct ViewportState {
    enum class Drag { None, Orbit, Pan, Dolly, Gizmo, Surface };
    Drag drag = Drag::None;
    glm::vec2 last_mouse{0.0f};           // viewport pixels
    std::optional<GizmoDrag> gizmo;       // the handle being dragged
    GizmoHandle hot = GizmoHandle::None;  // the handle under the cursor
    // The stitches whose boxes the last selecting click's ray met, nearest first, and which of
    // them is selected: Tab selects the next.
    std::vector<int> picked;
    std::size_t pick = 0;
};

// What the viewport shows and reads, besides the camera and the box it edits.
struct ViewportInput {
    const Document* doc = nullptr;
    int selected = -1;  // the selected stitch, whose box the handles and surface drag edit
    GizmoMode mode = GizmoMode::Translate;
    bool following = false;          // camera-follow is on
    bool keep_aspect = true;         // of the selected stitch
    Gesture active = Gesture::None;  // the gesture of the last edit, while it goes on
};

// What the artist did in the viewport besides moving the camera.
struct ViewportEdit {
    Gesture gesture = Gesture::None;  // of the box's edit
    bool new_gesture = false;         // a handle or surface drag began: a new undo step
    bool drop_cube = false;           // a left click while following: Command::DropCube
    int select = -1;                  // a click (or Tab) selected this stitch
    int candidates = 0;               // how many boxes that click met
    bool place_hint = false;          // a plain click on the model, on no box: say how to place
};

// The viewport's ImGui part, over the model the renderer draws there after the panels: the
// navigation (orbit, pan, zoom: changes `camera`), the gizmo handles and the surface drag of the
// selected stitch's box (*box, nullptr when none is selected), the handles drawn, and the
// selected stitch's error and warnings along the top. A plain left click selects the stitch
// whose box (or stamp, which lies in its box) the cursor's ray meets first, Tab the next one
// along that ray (edit->select); it never moves a box: surface drag is Shift + left drag.
// Returns true when it changed *box; *edit says as what.
bool viewport_window(const PanelRect& where, const ViewportInput& in, ViewportState& ui,
                     engine::OrbitCamera& camera, Box* box, ViewportEdit* edit);

// --- modals.cpp -----------------------------------------------------------------------------

enum class RecoverAnswer { None, Recover, Discard };
// While `offered`, the modal offering back the work autosaved at `when` (`stitches` stitches)
// for the document titled `title`. Returns the artist's answer on the frame it is given.
RecoverAnswer recover_modal(bool offered, const std::string& title, const std::string& when,
                            std::size_t stitches);

enum class UnsavedAnswer { None, Save, DontSave, Cancel };
// The unsaved-changes prompt for `title`, opened on a frame *ask is set (which it clears).
// Returns the artist's answer on the frame it is given (Esc: Cancel).
UnsavedAnswer unsaved_changes_modal(bool* ask, const std::string& title);

enum class SourceDirAnswer { None, Overwrite, Cancel };
// The prompt before an export replaces source files, saying `message` (the export's refusal);
// opened on a frame *ask is set (which it clears). Returns the answer on the frame it is given.
SourceDirAnswer source_dir_modal(bool* ask, const std::string& message);

}  // namespace texstitch::editor
