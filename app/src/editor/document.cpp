#include "editor/document.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "texstitch/io/files.h"

namespace fs = std::filesystem;

namespace texstitch::editor {

namespace {

std::string absolute_dir_of(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::absolute(path, ec);
    if (ec) p = fs::path(path);
    return p.lexically_normal().parent_path().string();
}

// `image` reduced by `scale` to `size`, taking one texel per block (a draft needs no filtering).
Image reduce(const Image& image, int scale, ImageSize size) {
    Image out = image;
    out.width = size.width;
    out.height = size.height;
    const std::size_t px = pixel_bytes(image);
    out.pixels.resize(static_cast<std::size_t>(size.width) * size.height * px);
    for (int y = 0; y < size.height; ++y) {
        const int sy = std::min(y * scale + scale / 2, image.height - 1);
        for (int x = 0; x < size.width; ++x) {
            const int sx = std::min(x * scale + scale / 2, image.width - 1);
            std::memcpy(
                out.pixels.data() + (static_cast<std::size_t>(y) * size.width + x) * px,
                image.pixels.data() + (static_cast<std::size_t>(sy) * image.width + sx) * px, px);
        }
    }
    return out;
}

}  // namespace

std::string unique_stitch_name(const io::Project& project, const std::string& name) {
    auto taken = [&](const std::string& n) {
        for (const io::ProjectStitch& s : project.stitches)
            if (s.name == n) return true;
        return false;
    };
    if (!taken(name)) return name;
    for (int i = 2;; ++i) {
        const std::string n = name + " " + std::to_string(i);
        if (!taken(n)) return n;
    }
}

std::string Document::open(const std::string& path, std::vector<std::string>* warnings) {
    io::Project project;
    std::string project_path;
    std::vector<std::string> found;
    if (io::lower_extension(path) == ".json") {
        std::string err = io::load_project(path, &project, &found);
        if (!err.empty()) return err;
        project.directory = absolute_dir_of(path);
        std::error_code ec;
        project_path = fs::absolute(path, ec).lexically_normal().string();
    } else {
        project.directory = absolute_dir_of(path);
        project.model = io::file_name(path);
    }
    auto model = std::make_unique<io::Model>();
    std::string err = io::load_model(io::resolve_path(project, project.model), model.get());
    if (!err.empty()) return err;
    found.insert(found.end(), model->warnings.begin(), model->warnings.end());
    std::vector<Image> sources(model->images.size());
    for (std::size_t i = 0; i < model->images.size(); ++i) {
        if (!model->images[i].used) continue;
        io::ImageFileInfo info;
        err = io::read_model_image(*model, i, &sources[i], &info);
        if (!err.empty()) return err;
    }
    // The draft for drags on large textures: every image reduced by one scale (nearest).
    int largest = 0;
    for (const ImageSize& size : model->scene.image_sizes)
        largest = std::max({largest, size.width, size.height});
    const int scale = largest > kDraftThreshold ? (largest + kDraftSize - 1) / kDraftSize : 1;
    std::unique_ptr<Stitcher> draft_stitcher;
    std::unique_ptr<LivePreview> draft;
    if (scale > 1) {
        Scene reduced = model->scene;
        std::vector<Image> small(sources.size());
        for (std::size_t i = 0; i < sources.size(); ++i) {
            ImageSize& size = reduced.image_sizes[i];
            size = {std::max(1, (size.width + scale - 1) / scale),
                    std::max(1, (size.height + scale - 1) / scale)};
            if (sources[i].pixels.empty()) continue;
            small[i] = reduce(sources[i], scale, size);
        }
        draft_stitcher = std::make_unique<Stitcher>(reduced);
        draft = std::make_unique<LivePreview>(*draft_stitcher, std::move(small));
    }
    // Everything read: replace the document.
    preview_.reset();
    draft_.reset();
    stitcher_ = std::make_unique<Stitcher>(model->scene);
    model_ = std::move(model);
    preview_ = std::make_unique<LivePreview>(*stitcher_, std::move(sources));
    draft_stitcher_ = std::move(draft_stitcher);
    draft_ = std::move(draft);
    draft_scale_ = scale;
    drafted_revision_ = 0;
    history_ = std::make_unique<History<io::Project>>(project);
    project_path_ = project_path;
    saved_json_ = project_path.empty() ? std::string() : io::project_to_json(project);
    {
        std::error_code ec;
        opened_path_ = fs::absolute(path, ec).lexically_normal().string();
    }
    autosaved_json_.clear();
    details_.clear();
    report_ = {};
    report_stitches_.clear();
    stitch_errors_.clear();
    ++revision_;
    previewed_revision_ = 0;
    if (warnings) warnings->insert(warnings->end(), found.begin(), found.end());
    return {};
}

std::string Document::title() const {
    if (!loaded()) return "texstitch";
    if (!project_path_.empty()) return io::file_name(project_path_);
    return io::file_name(model_->path) + " (unsaved project)";
}

bool Document::modified() const {
    if (!loaded()) return false;
    if (project_path_.empty()) return !project().stitches.empty();
    return io::project_to_json(project()) != saved_json_;
}

void Document::edit(io::Project next, bool new_step) {
    if (!history_) return;
    if (new_step)
        history_->push(std::move(next));
    else
        history_->amend(std::move(next));
    ++revision_;
}

bool Document::undo() {
    if (!history_ || !history_->undo()) return false;
    ++revision_;
    return true;
}

bool Document::redo() {
    if (!history_ || !history_->redo()) return false;
    ++revision_;
    return true;
}

const LoadedDetail& Document::detail_of(const io::ProjectStitch& stitch) const {
    return details_.image(io::resolve_path(project(), stitch.detail));
}

const LoadedDetail& Document::image_of(const std::string& project_path) const {
    return details_.image(io::resolve_path(project(), project_path));
}

const StitchReport* Document::report_of(int index) const {
    const auto it = std::find(report_stitches_.begin(), report_stitches_.end(), index);
    if (it == report_stitches_.end()) return nullptr;
    return &report_.stitches[static_cast<std::size_t>(it - report_stitches_.begin())];
}

std::string Document::add_stitch(const std::string& image_path, const Box& box, int* index) {
    if (!loaded()) return "open a model first";
    io::Project next = project();
    io::ProjectStitch s;
    std::error_code ec;
    const std::string absolute = fs::absolute(image_path, ec).lexically_normal().string();
    s.detail = io::relative_path(next.directory, absolute);
    s.name = unique_stitch_name(next, fs::path(image_path).stem().string());
    s.box = box;
    const LoadedDetail& d = detail_of(s);
    if (!d.error.empty()) return d.error;
    next.stitches.push_back(s);
    edit(std::move(next), true);
    if (index) *index = static_cast<int>(project().stitches.size()) - 1;
    return {};
}

// The image at `image_path` for stitch `index`: its absolute path and decoded pixels, or why not.
std::string Document::image_for_stitch(int index, const std::string& image_path,
                                       std::string* absolute, const LoadedDetail** image) {
    if (!loaded() || index < 0 || index >= static_cast<int>(project().stitches.size()))
        return "select a stitch first";
    std::error_code ec;
    *absolute = fs::absolute(image_path, ec).lexically_normal().string();
    *image = &details_.image(*absolute);
    return (*image)->error;
}

std::string Document::add_map(int index, const std::string& image_path, MapKind* kind) {
    std::string absolute;
    const LoadedDetail* d = nullptr;
    const std::string err = image_for_stitch(index, image_path, &absolute, &d);
    if (!err.empty()) return err;
    io::Project next = project();
    io::ProjectMap m;
    m.image = io::relative_path(next.directory, absolute);
    m.kind = app::guess_map_kind(absolute, d->image);
    if (kind) *kind = m.kind;
    next.stitches[static_cast<std::size_t>(index)].maps.push_back(m);
    edit(std::move(next), true);
    return {};
}

std::string Document::set_mask(int index, const std::string& image_path) {
    std::string absolute;
    const LoadedDetail* d = nullptr;
    const std::string err = image_for_stitch(index, image_path, &absolute, &d);
    if (!err.empty()) return err;
    io::Project next = project();
    next.stitches[static_cast<std::size_t>(index)].mask =
        io::relative_path(next.directory, absolute);
    edit(std::move(next), true);
    return {};
}

std::string Document::replace_detail(int index, const std::string& image_path) {
    std::string absolute;
    const LoadedDetail* d = nullptr;
    const std::string err = image_for_stitch(index, image_path, &absolute, &d);
    if (!err.empty()) return err;
    io::Project next = project();
    next.stitches[static_cast<std::size_t>(index)].detail =
        io::relative_path(next.directory, absolute);
    edit(std::move(next), true);
    return {};
}

app::CollectedLayers Document::collect_layers() {
    app::CollectedLayers c = app::collect_layers(project(), scene(), details_);
    // Pyramids of old strengths, masks or images pile up as the artist edits; drop them now and
    // then. Both previews compare layers by pyramid pointer, so they start afresh.
    if (details_.trim(32)) {
        preview_->reset();
        if (draft_) draft_->reset();
        previewed_revision_ = drafted_revision_ = 0;
    }
    return c;
}

bool Document::update_preview(std::vector<ImageRect>* dirty) {
    if (!loaded() || previewed_revision_ == revision_) return false;
    previewed_revision_ = revision_;
    app::CollectedLayers c = collect_layers();
    report_stitches_ = std::move(c.owners);
    stitch_errors_ = std::move(c.errors);
    const auto t0 = std::chrono::steady_clock::now();
    report_ = preview_->update(c.layers, dirty);
    last_stitch_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return true;
}

bool Document::update_draft(std::vector<ImageRect>* dirty) {
    if (!draft_ || drafted_revision_ == revision_) return false;
    drafted_revision_ = revision_;
    // The panels keep showing the last exact stitch's report, owners and errors.
    const app::CollectedLayers c = collect_layers();
    const auto t0 = std::chrono::steady_clock::now();
    draft_->update(c.layers, dirty);
    last_draft_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return true;
}

const std::vector<Image>& Document::draft_images() const {
    static const std::vector<Image> none;
    return draft_ ? draft_->images() : none;
}

std::string Document::save(const std::string& path) {
    if (!loaded()) return "nothing to save";
    io::Project p = project();
    std::error_code ec;
    const std::string absolute = fs::absolute(path, ec).lexically_normal().string();
    const std::string dir = fs::path(absolute).parent_path().string();
    if (dir != p.directory) {
        // Keep every path pointing at the same file from the new folder.
        io::for_each_path(p, [&](std::string& file) {
            file = io::relative_path(dir, io::resolve_path(p, file));
        });
        p.directory = dir;
    }
    const std::string err = io::save_project(absolute, p);
    if (!err.empty()) return err;
    const bool moved = p.directory != project().directory;
    if (moved) history_->amend(p);  // same files, new relative paths: not an undo step
    discard_recovery();
    project_path_ = absolute;
    opened_path_ = absolute;
    saved_json_ = io::project_to_json(p);
    return {};
}

std::string Document::export_textures(const std::string& out_dir, bool allow_source_dir,
                                      app::ExitCode* code, std::vector<std::string>* written) {
    if (!loaded()) {
        *code = app::kExitUsage;
        return "nothing to export";
    }
    app::BakeOptions options;
    options.out_dir = out_dir;
    options.allow_source_dir = allow_source_dir;
    // A glTF model gets its copy beside the textures, under its own name: the asset, ready to
    // drop back into the pipeline.
    const std::string ext = io::lower_extension(model_->path);
    if (ext == ".gltf" || ext == ".glb")
        options.gltf_out = (fs::path(out_dir) / io::file_name(model_->path)).string();
    app::BakeResult result;
    const std::string err = app::bake(project(), options, &result, code);
    if (written) {
        for (const app::BakeOutput& o : result.outputs) written->push_back(o.path);
        if (!result.gltf_written.empty()) written->push_back(result.gltf_written);
    }
    return err;
}

namespace {

// FNV-1a: a stable, short file name for a path.
std::string path_key(const std::string& path) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : path) h = (h ^ c) * 1099511628211ull;
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

// The project with every path absolute, so the recovery file means the same from any folder.
io::Project with_absolute_paths(io::Project p) {
    io::for_each_path(p, [&](std::string& file) { file = io::resolve_path(p, file); });
    return p;
}

}  // namespace

std::string Document::default_recovery_dir() {
    const char* state = std::getenv("XDG_STATE_HOME");
    if (state && *state) return (fs::path(state) / "texstitch" / "recovery").string();
    const char* home = std::getenv("HOME");
    if (home && *home)
        return (fs::path(home) / ".local" / "state" / "texstitch" / "recovery").string();
    return (fs::temp_directory_path() / "texstitch-recovery").string();
}

std::string Document::recovery_file() const {
    if (!loaded() || opened_path_.empty()) return {};
    return (fs::path(recovery_dir_) / (path_key(opened_path_) + ".json")).string();
}

std::string Document::autosave() {
    if (!loaded()) return {};
    const std::string now = io::project_to_json(project());
    if (now == autosaved_json_) return {};
    if (!modified()) {
        discard_recovery();
        autosaved_json_ = now;
        return {};
    }
    nlohmann::json doc;
    doc["texstitchRecovery"] = 1;
    doc["for"] = opened_path_;
    const std::time_t t = std::time(nullptr);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M", std::localtime(&t));
    doc["written"] = when;
    doc["project"] = nlohmann::json::parse(io::project_to_json(with_absolute_paths(project())));
    std::error_code ec;
    fs::create_directories(recovery_dir_, ec);
    const std::string text = doc.dump(2) + "\n";
    const std::string err =
        io::write_file_atomic(recovery_file(), std::vector<std::uint8_t>(text.begin(), text.end()));
    if (err.empty()) autosaved_json_ = now;
    return err;
}

void Document::discard_recovery() {
    const std::string f = recovery_file();
    std::error_code ec;
    if (!f.empty()) fs::remove(f, ec);
    autosaved_json_.clear();
}

bool Document::find_recovery(const std::string& dir, const std::string& path, io::Project* out,
                             std::string* when) {
    std::error_code ec;
    const std::string key = fs::absolute(path, ec).lexically_normal().string();
    const std::string file = (fs::path(dir) / (path_key(key) + ".json")).string();
    std::vector<std::uint8_t> bytes;
    if (!fs::exists(file, ec) || !io::read_file(file, &bytes, 64ull << 20).empty()) return false;
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(bytes.begin(), bytes.end());
    } catch (const nlohmann::json::exception&) {
        return false;
    }
    if (!doc.is_object() || !doc.contains("for") || !doc["for"].is_string() ||
        doc["for"].get<std::string>() != key || !doc.contains("project"))
        return false;
    const std::string folder = fs::path(key).parent_path().string();
    io::Project p;
    if (!io::parse_project(doc["project"].dump(), io::file_name(file), folder, &p, nullptr).empty())
        return false;
    // Back to paths relative to the folder of the file that was opened.
    io::for_each_path(p, [&](std::string& f) { f = io::relative_path(folder, f); });
    *out = std::move(p);
    if (when) *when = doc.value("written", std::string());
    return true;
}

void Document::recover(const io::Project& recovered) {
    if (!loaded()) return;
    io::Project p = recovered;
    p.directory = project().directory;
    p.model = project().model;  // the model that is open
    edit(std::move(p), true);
}

}  // namespace texstitch::editor
