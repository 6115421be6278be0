// texstitch editor: the open document, GL-free. It holds the model, its decoded textures, the
// project (the stack of stitches) with its undo history, the details, and the live preview that
// re-stitches incrementally after every edit. The editor's window shows what this holds; the
// tests drive it directly too.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bake.h"
#include "editor/history.h"
#include "layers.h"
#include "texstitch/io/image_io.h"
#include "texstitch/io/model.h"
#include "texstitch/io/project.h"
#include "texstitch/live_preview.h"
#include "texstitch/stitch.h"

namespace texstitch::editor {

// A detail image as the editor holds it: decoded once (path absolute; error "" when fine).
using LoadedDetail = app::DetailCache::Source;

class Document {
  public:
    Document() = default;
    Document(const Document&) = delete;
    Document& operator=(const Document&) = delete;

    // Opens a model (.gltf, .glb, .obj) as a new untitled project, or a project (.json). On error
    // the document is left as it was and the one-line error is returned. `warnings` receives the
    // loader's and the project's warnings.
    std::string open(const std::string& path, std::vector<std::string>* warnings);
    bool loaded() const { return model_ != nullptr; }

    const io::Model& model() const { return *model_; }
    const Scene& scene() const { return model_->scene; }
    const io::Project& project() const { return history_->current(); }
    const std::string& project_path() const { return project_path_; }  // "" until saved
    std::string title() const;  // "tattoo.json" or "CesiumMan.gltf (unsaved project)"
    bool modified() const;      // the project differs from the last one saved or opened

    // Every change to the project goes through edit(): a new undo step, or (new_step = false)
    // an amendment of the current one, as the many updates of one drag are.
    void edit(io::Project next, bool new_step);
    bool undo();
    bool redo();
    bool can_undo() const { return history_ && history_->can_undo(); }
    bool can_redo() const { return history_ && history_->can_redo(); }
    std::size_t undo_steps() const { return history_ ? history_->undo_steps() : 0; }
    // Incremented by every edit, undo and redo.
    std::uint64_t revision() const { return revision_; }

    // The detail a stitch uses (decoded on first use, then cached; check ->error).
    const LoadedDetail& detail_of(const io::ProjectStitch& stitch) const;
    // Any image a stitch names (a further map, the mask), by its path in the project.
    const LoadedDetail& image_of(const std::string& project_path) const;
    // Adds a stitch on top of the stack showing `image_path` in `box`, as a new undo step.
    // Returns "" or the image's error (nothing is added then).
    std::string add_stitch(const std::string& image_path, const Box& box, int* index);

    // Adds the image as a further map of stitch `index` (its kind guessed from the file: see
    // app::guess_map_kind), or sets the stitch's mask; each a new undo step. Returns "" or the
    // image's error (nothing changes then).
    std::string add_map(int index, const std::string& image_path, MapKind* kind);
    std::string set_mask(int index, const std::string& image_path);
    // Points stitch `index`'s own detail at another image (relinks a missing one), keeping its
    // box, maps and options; a new undo step. Returns "" or the image's error (nothing changes).
    std::string replace_detail(int index, const std::string& image_path);

    // Re-stitches what changed since the last call (nothing when nothing did). `dirty`
    // receives the texel rects of the images that changed, for upload. Returns true if it ran.
    bool update_preview(std::vector<ImageRect>* dirty);
    const std::vector<Image>& preview_images() const { return preview_->images(); }
    const std::vector<Image>& source_images() const { return preview_->sources(); }
    // The latest report, and which stitch of the project each of its entries belongs to.
    const StackReport& report() const { return report_; }
    const std::vector<int>& report_stitches() const { return report_stitches_; }
    // The report entry of stitch `index` of the project (its own detail's, when it has further
    // maps), or nullptr when the last exact stitch did not stamp it (hidden, or an error).
    const StitchReport* report_of(int index) const;
    // Errors of stitches that could not be previewed (detail unreadable, bad box), per stitch.
    const std::map<int, std::string>& stitch_errors() const { return stitch_errors_; }
    double last_stitch_ms() const { return last_stitch_ms_; }

    // The draft preview for drags on large textures (the issue allows a reduced-resolution
    // preview while dragging, provided the result on release is exact): the same stack stitched
    // into copies of the textures reduced by draft_scale() (at most kDraftSize across). Only
    // when some texture is larger than kDraftThreshold; draft_scale() is 1 otherwise.
    static constexpr int kDraftThreshold = 2048, kDraftSize = 1024;
    int draft_scale() const { return draft_scale_; }
    // Like update_preview, into the draft; `dirty` receives rects of the draft images.
    bool update_draft(std::vector<ImageRect>* dirty);
    double last_draft_ms() const { return last_draft_ms_; }
    // The draft's images (empty when there is no draft), each reduced by draft_scale().
    const std::vector<Image>& draft_images() const;

    // Writes the project (atomically). Saving under a new path rewrites its relative paths.
    std::string save(const std::string& path);
    // Bakes the current project into `out_dir` with the same pipeline as `texstitch bake`, so
    // the files are byte-for-byte what the command line writes for the saved project, and for a
    // glTF or GLB model writes its copy there too (`bake --gltf OUT_DIR/<model file name>`).
    std::string export_textures(const std::string& out_dir, bool allow_source_dir,
                                app::ExitCode* code, std::vector<std::string>* written);

    // Crash recovery. While the project has unsaved changes, the editor calls autosave() now and
    // then: the project, with absolute paths, goes to a recovery file named after the file that
    // was opened, in recovery_dir() (default $XDG_STATE_HOME/texstitch/recovery, else
    // ~/.local/state/texstitch/recovery). Saving, or closing cleanly, deletes it; after a crash
    // it is still there, and opening the same file again offers it back (find_recovery).
    static std::string default_recovery_dir();
    void set_recovery_dir(const std::string& dir) { recovery_dir_ = dir; }
    const std::string& recovery_dir() const { return recovery_dir_; }
    std::string recovery_file() const;  // for the open document; "" when none is open
    // Writes the recovery file if the project changed since the last autosave and differs from
    // what was saved (deletes it when it no longer differs). Returns "" or the error.
    std::string autosave();
    void discard_recovery();
    // A recovery file in `dir` for the model or project at `path`: its project (paths made
    // relative to `path`'s folder again, as a project there has them) and when it was written
    // (local time, "2026-12-13 09:30"). Returns false when there is none, or it cannot be read.
    static bool find_recovery(const std::string& dir, const std::string& path, io::Project* out,
                              std::string* when);
    // Replaces the project with a recovered one, as an undo step; it counts as unsaved.
    void recover(const io::Project& recovered);

    Stitcher& stitcher() { return *stitcher_; }
    const Stitcher& stitcher() const { return *stitcher_; }

  private:
    std::unique_ptr<io::Model> model_;
    std::unique_ptr<History<io::Project>> history_;
    std::unique_ptr<Stitcher> stitcher_;
    std::unique_ptr<LivePreview> preview_;
    // The draft: its own stitcher over the scene with reduced image sizes, and its preview.
    std::unique_ptr<Stitcher> draft_stitcher_;
    std::unique_ptr<LivePreview> draft_;
    int draft_scale_ = 1;
    std::uint64_t drafted_revision_ = 0;
    // The visible, appliable stitches as layers (errors recorded per stitch), for either preview.
    app::CollectedLayers collect_layers();
    std::string image_for_stitch(int index, const std::string& image_path, std::string* absolute,
                                 const LoadedDetail** image);
    double last_draft_ms_ = 0.0;
    mutable app::DetailCache details_;  // a cache: filled by const lookups too
    std::string project_path_;
    std::string saved_json_;
    std::string opened_path_;  // the file opened (or last saved as): the recovery file's key
    std::string recovery_dir_ = default_recovery_dir();
    std::string autosaved_json_;
    std::uint64_t revision_ = 1, previewed_revision_ = 0;
    StackReport report_;
    std::vector<int> report_stitches_;
    std::map<int, std::string> stitch_errors_;
    double last_stitch_ms_ = 0.0;
};

// "name", or "name 2", "name 3", ... whichever no stitch of `project` uses yet.
std::string unique_stitch_name(const io::Project& project, const std::string& name);

}  // namespace texstitch::editor
