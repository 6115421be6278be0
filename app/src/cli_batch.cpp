#include "cli_batch.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "bake.h"
#include "cli_print.h"
#include "shared_inputs.h"
#include "texstitch/io/files.h"
#include "texstitch/io/project.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace texstitch::app {

namespace {

// The record a finished bake leaves in its output folder: what it read and what it wrote, so a
// later batch can tell that the outputs are newer than every input and skip the project.
constexpr const char* kManifest = ".texstitch-bake.json";

std::string trim(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t\r\n");
    if (a == std::string::npos) return {};
    const std::size_t b = s.find_last_not_of(" \t\r\n");
    return s.substr(a, b - a + 1);
}

std::string absolute(const std::string& path) {
    return fs::absolute(path).lexically_normal().string();
}

std::string stem_of(const std::string& path) {
    return fs::path(path).stem().string();
}

std::string clock_text(double seconds) {
    const long s = static_cast<long>(seconds + 0.5);
    char buf[32];
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    return buf;
}

// The files a model reads besides itself: a .gltf's buffers (its images come from the loaded
// model), an .obj's material libraries.
void model_side_files(const std::string& model_path, std::vector<std::string>* out) {
    const std::string ext = io::lower_extension(model_path);
    const fs::path dir = fs::path(model_path).parent_path();
    std::vector<std::uint8_t> bytes;
    if (!io::read_file(model_path, &bytes).empty()) return;
    if (ext == ".gltf") {
        const json j = json::parse(bytes.begin(), bytes.end(), nullptr, false);
        if (!j.is_object() || !j.contains("buffers") || !j["buffers"].is_array()) return;
        for (const json& b : j["buffers"]) {
            if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
            const std::string uri = b["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0) continue;
            out->push_back((dir / io::uri_decode(uri)).lexically_normal().string());
        }
    } else if (ext == ".obj") {
        std::istringstream in(std::string(bytes.begin(), bytes.end()));
        std::string line;
        while (std::getline(in, line)) {
            line = trim(line);
            if (line.rfind("mtllib", 0) != 0) continue;
            const std::string name = trim(line.substr(6));
            if (!name.empty()) out->push_back((dir / name).lexically_normal().string());
        }
    }
}

// Every file a project's bake read: the project, the model and its side files and textures,
// and each stitch's detail, mask and maps.
std::vector<std::string> bake_inputs(const std::string& project_path, const io::Project& project,
                                     const io::Model& model) {
    std::vector<std::string> in = {project_path};
    io::Project p = project;
    io::for_each_path(p, [&](std::string& path) {
        if (!path.empty()) in.push_back(absolute(io::resolve_path(project, path)));
    });
    model_side_files(absolute(io::resolve_path(project, project.model)), &in);
    for (const io::ModelImage& mi : model.images)
        if (!mi.path.empty()) in.push_back(absolute(mi.path));
    std::sort(in.begin(), in.end());
    in.erase(std::unique(in.begin(), in.end()), in.end());
    return in;
}

std::string write_manifest(const std::string& out_dir, const std::string& project_path,
                           const std::vector<std::string>& inputs, const BakeResult& result) {
    json j;
    j["version"] = 1;
    j["project"] = project_path;
    j["inputs"] = inputs;
    j["outputs"] = json::array();
    for (const BakeOutput& o : result.outputs) j["outputs"].push_back(fs::path(o.path).filename());
    const std::string text = j.dump(2) + "\n";
    return io::write_file_atomic((fs::path(out_dir) / kManifest).string(),
                                 std::vector<std::uint8_t>(text.begin(), text.end()));
}

// True when `out_dir` holds a finished bake of `project_path` whose every output (and record) is
// newer than every input it read.
bool up_to_date(const std::string& out_dir, const std::string& project_path) {
    const std::string record = (fs::path(out_dir) / kManifest).string();
    std::vector<std::uint8_t> bytes;
    if (!io::read_file(record, &bytes).empty()) return false;
    const json j = json::parse(bytes.begin(), bytes.end(), nullptr, false);
    if (!j.is_object() || !j.contains("version") || j["version"] != 1 || !j.contains("project") ||
        !j["project"].is_string() || j["project"].get<std::string>() != project_path ||
        !j.contains("inputs") || !j["inputs"].is_array() || !j.contains("outputs") ||
        !j["outputs"].is_array())
        return false;
    std::error_code ec;
    fs::file_time_type oldest_output = fs::last_write_time(record, ec);
    if (ec) return false;
    for (const json& o : j["outputs"]) {
        if (!o.is_string()) return false;
        const fs::file_time_type t =
            fs::last_write_time(fs::path(out_dir) / o.get<std::string>(), ec);
        if (ec) return false;  // an output is gone
        oldest_output = std::min(oldest_output, t);
    }
    for (const json& i : j["inputs"]) {
        if (!i.is_string()) return false;
        const fs::file_time_type t = fs::last_write_time(i.get<std::string>(), ec);
        if (ec || t >= oldest_output) return false;  // gone, or changed since the bake
    }
    return true;
}

enum class Status { Pending, Baked, Skipped, Failed, NotStarted };

struct Job {
    std::string given;     // the project path as given
    std::string path;      // absolute
    std::string out_dir;   // OUT_ROOT/<stem>
    std::string model;     // absolute, once the project parsed
    io::Project project;
    std::vector<std::string> warnings;  // the project's own warnings
    Status status = Status::Pending;
    std::string error;
    int exit_code = 0;
    double seconds = 0;
};

// What the batch prints, from any job's thread: one line (or one JSON line) per project as it
// finishes, and on a terminal the progress bar under them.
class Reporter {
  public:
    // Writes to its own duplicate of standard error: the image decoder points descriptor 2 at
    // /dev/null while it decodes (io/src/image_io.cpp), which would swallow a line another job
    // prints meanwhile.
    Reporter(std::size_t total, bool json_lines)
        : total_(total), json_(json_lines), start_(std::chrono::steady_clock::now()) {
        const int fd = ::dup(STDERR_FILENO);
        err_ = fd >= 0 ? ::fdopen(fd, "w") : nullptr;
        if (!err_) err_ = stderr;
        terminal_ = isatty(::fileno(err_)) == 1;
    }
    ~Reporter() {
        if (err_ != stderr) std::fclose(err_);
    }
    Reporter(const Reporter&) = delete;
    Reporter& operator=(const Reporter&) = delete;

    // A line of the batch's own (the summary), in turn with the projects' lines.
    void line(const std::string& text) {
        std::lock_guard<std::mutex> lock(mutex_);
        clear_bar();
        std::fprintf(err_, "%s\n", text.c_str());
        std::fflush(err_);
    }

    double elapsed() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

    void finished(const Job& job, const BakeResult* result) {
        std::lock_guard<std::mutex> lock(mutex_);
        ++done_;
        clear_bar();
        const std::string n = "[" + std::to_string(done_) + "/" + std::to_string(total_) + "] ";
        if (job.status == Status::Baked) {
            for (const std::string& w : result->warnings)
                std::fprintf(err_, "%s: warning: %s\n", job.given.c_str(), w.c_str());
            for (std::size_t i = 0; i < result->report.stitches.size(); ++i) {
                for (const Warning& w : result->report.stitches[i].warnings)
                    std::fprintf(err_, "%s: warning: stitch '%s': %s\n", job.given.c_str(),
                                 result->stitch_names[i].c_str(), w.message.c_str());
            }
            std::fprintf(err_, "%sbaked %s: %zu texture%s in %s (%.2f s)\n", n.c_str(),
                         job.given.c_str(), result->outputs.size(),
                         result->outputs.size() == 1 ? "" : "s", job.out_dir.c_str(), job.seconds);
        } else if (job.status == Status::Skipped) {
            std::fprintf(err_, "%sskipped %s: up to date in %s\n", n.c_str(), job.given.c_str(),
                         job.out_dir.c_str());
        } else {
            std::fprintf(err_, "%sfailed %s: %s\n", n.c_str(), job.given.c_str(),
                         job.error.c_str());
        }
        if (json_) {
            json j;
            if (job.status == Status::Baked) j = bake_summary_json(*result);
            j["project"] = job.given;
            j["out"] = job.out_dir;
            j["status"] = job.status == Status::Baked     ? "baked"
                          : job.status == Status::Skipped ? "skipped"
                                                          : "failed";
            j["ok"] = job.status != Status::Failed;
            if (job.status == Status::Failed) {
                j["error"] = job.error;
                j["exitCode"] = job.exit_code;
            }
            j["seconds"] = job.seconds;
            std::cout << j.dump() << "\n" << std::flush;
        }
        std::fflush(err_);
        draw_bar();
    }

    // Redraws the bar (the elapsed time moves on between projects).
    void tick() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!terminal_) return;
        clear_bar();
        draw_bar();
    }

    void end() {
        std::lock_guard<std::mutex> lock(mutex_);
        clear_bar();
    }

  private:
    void clear_bar() {
        if (terminal_ && drawn_) std::fputs("\r\033[K", err_);
        drawn_ = false;
    }
    void draw_bar() {
        if (!terminal_) return;
        std::fputs(progress_line(done_, total_, elapsed(), 30).c_str(), err_);
        std::fflush(err_);
        drawn_ = true;
    }

    std::mutex mutex_;
    std::size_t total_;
    std::size_t done_ = 0;
    bool json_;
    std::FILE* err_ = nullptr;
    bool terminal_ = false;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace

std::string read_project_list(const std::string& list_path, std::vector<std::string>* out) {
    std::vector<std::uint8_t> bytes;
    const std::string err = io::read_file(list_path, &bytes);
    if (!err.empty()) return err;
    const fs::path dir = fs::absolute(list_path).parent_path();
    std::istringstream in(std::string(bytes.begin(), bytes.end()));
    std::string line;
    while (std::getline(in, line)) {
        line = trim(line);
        if (line.empty() || line[0] == '#') continue;
        const fs::path p(line);
        out->push_back(p.is_absolute() ? line : (dir / p).lexically_normal().string());
    }
    return {};
}

std::string check_stems(const std::vector<std::string>& projects) {
    std::map<std::string, std::string> seen;
    for (const std::string& p : projects) {
        const std::string stem = stem_of(p);
        auto [it, fresh] = seen.emplace(stem, p);
        if (!fresh) {
            return "two projects share the name '" + stem + "' (" + it->second + " and " + p +
                   "): their textures would both go to OUT_ROOT/" + stem +
                   "; rename one, or bake them in separate runs";
        }
    }
    return {};
}

std::vector<std::size_t> select_projects(std::size_t n, const BatchArgs& batch) {
    std::size_t first = 0, last = n;  // [first, last)
    if (batch.slice_count > 0) {
        const std::size_t k = static_cast<std::size_t>(batch.slice_count);
        const std::size_t i = static_cast<std::size_t>(batch.slice_index);
        const std::size_t base = n / k, extra = n % k;
        first = i * base + std::min(i, extra);
        last = first + base + (i < extra ? 1 : 0);
    } else if (batch.range_first > 0) {
        first = std::min(n, static_cast<std::size_t>(batch.range_first - 1));
        last = std::min(n, static_cast<std::size_t>(batch.range_last));
    }
    std::vector<std::size_t> out;
    for (std::size_t i = first; i < last; ++i) out.push_back(i);
    return out;
}

std::string progress_line(std::size_t done, std::size_t total, double elapsed_seconds,
                          int width) {
    const std::size_t w = static_cast<std::size_t>(std::max(width, 1));
    const std::size_t filled = total == 0 ? w : std::min(w, done * w / total);
    std::string s = "[" + std::string(filled, '#') + std::string(w - filled, '.') + "] " +
                    std::to_string(done) + "/" + std::to_string(total) + " projects  elapsed " +
                    clock_text(elapsed_seconds) + "  left ";
    if (done == 0 || done > total)
        s += "--:--";
    else
        s += clock_text(elapsed_seconds / static_cast<double>(done) *
                        static_cast<double>(total - done));
    return s;
}

std::uint64_t default_memory_budget() {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page <= 0) return 4ull << 30;
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2;
}

int run_batch(const BakeArgs& a) {
    std::vector<std::string> given = a.projects;
    if (!a.batch.list.empty()) {
        const std::string err = read_project_list(a.batch.list, &given);
        if (!err.empty()) {
            std::fprintf(stderr, "texstitch bake: %s\n", err.c_str());
            return kExitBadInput;
        }
    }
    if (given.empty()) {
        std::fprintf(stderr, "texstitch bake: %s: no project in the list\n", a.batch.list.c_str());
        return kExitBadInput;
    }
    // Over the whole list, before slicing: every farm task refuses the same list.
    const std::string stems = check_stems(given);
    if (!stems.empty()) {
        std::fprintf(stderr, "texstitch bake: %s\n", stems.c_str());
        return kExitUsage;
    }

    std::vector<Job> jobs;
    for (std::size_t i : select_projects(given.size(), a.batch)) {
        Job j;
        j.given = given[i];
        j.path = absolute(given[i]);
        j.out_dir = (fs::path(a.out_dir) / stem_of(given[i])).string();
        jobs.push_back(std::move(j));
    }
    Reporter reporter(jobs.size(), a.json);
    SharedInputs shared;
    std::vector<std::size_t> to_bake;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        Job& j = jobs[i];
        if (!a.batch.force && up_to_date(j.out_dir, j.path)) {
            j.status = Status::Skipped;
            reporter.finished(j, nullptr);
            continue;
        }
        const std::string err = io::load_project(j.path, &j.project, &j.warnings);
        if (!err.empty()) {
            j.status = Status::Failed;
            j.error = err;
            j.exit_code = kExitBadInput;
            reporter.finished(j, nullptr);
            continue;
        }
        j.model = absolute(io::resolve_path(j.project, j.project.model));
        shared.expect_model(j.model);
        to_bake.push_back(i);
    }

    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t workers = std::min<std::size_t>(
        to_bake.size(), a.batch.jobs > 0 ? static_cast<std::size_t>(a.batch.jobs) : cores);
    BakeOptions options = a.options;
    options.gltf_out.clear();
    if (options.threads <= 0)
        options.threads = static_cast<int>(std::max<std::size_t>(1, cores / std::max<std::size_t>(workers, 1)));
    const std::uint64_t budget =
        a.batch.memory_budget > 0 ? a.batch.memory_budget : default_memory_budget();

    std::atomic<bool> stop{false};
    for (const Job& j : jobs) stop = stop || (a.batch.fail_fast && j.status == Status::Failed);
    std::atomic<std::size_t> next{0};
    std::mutex budget_mutex;
    std::condition_variable budget_cv;
    std::uint64_t reserved = 0;
    std::size_t running = 0;
    std::atomic<std::size_t> finished{0};

    const auto work = [&] {
        for (;;) {
            const std::size_t k = next++;
            if (k >= to_bake.size()) return;
            Job& j = jobs[to_bake[k]];
            if (stop) {
                j.status = Status::NotStarted;
                shared.release_model(j.model);
                ++finished;
                continue;
            }
            // Start when the estimate fits beside what runs, or when nothing runs (a project
            // bigger than the budget still bakes, alone).
            const std::uint64_t need = shared.estimate(j.project, j.model);
            {
                std::unique_lock<std::mutex> lock(budget_mutex);
                budget_cv.wait(lock, [&] { return running == 0 || reserved + need <= budget; });
                reserved += need;
                ++running;
            }
            const auto t0 = std::chrono::steady_clock::now();
            BakeOptions o = options;
            o.out_dir = j.out_dir;
            BakeResult result;
            result.warnings = j.warnings;
            ExitCode code = kExitOk;
            std::string err = bake(j.project, o, &result, &code, &shared);
            if (err.empty()) {
                err = write_manifest(j.out_dir, j.path, bake_inputs(j.path, j.project, result.model),
                                     result);
                if (!err.empty()) code = kExitWriteFailed;
            }
            j.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (err.empty()) {
                j.status = Status::Baked;
            } else {
                j.status = Status::Failed;
                j.error = err;
                j.exit_code = code;
                if (a.batch.fail_fast) stop = true;
            }
            {
                std::lock_guard<std::mutex> lock(budget_mutex);
                reserved -= need;
                --running;
            }
            budget_cv.notify_all();
            shared.release_model(j.model);
            reporter.finished(j, j.status == Status::Baked ? &result : nullptr);
            ++finished;
        }
    };
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < workers; ++t) threads.emplace_back(work);
    while (finished < to_bake.size()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
        reporter.tick();
    }
    for (std::thread& t : threads) t.join();
    reporter.end();

    std::size_t baked = 0, skipped = 0, not_started = 0;
    std::vector<const Job*> failed;
    for (const Job& j : jobs) {
        baked += j.status == Status::Baked;
        skipped += j.status == Status::Skipped;
        not_started += j.status == Status::NotStarted || j.status == Status::Pending;
        if (j.status == Status::Failed) failed.push_back(&j);
    }
    std::string names;
    for (const Job* j : failed) names += (names.empty() ? "" : ", ") + j->given;
    char counts[160];
    std::snprintf(counts, sizeof counts, "batch: %zu baked, %zu skipped (up to date), %zu failed",
                  baked, skipped, failed.size());
    std::string summary = counts;
    if (not_started > 0)
        summary += ", " + std::to_string(not_started) + " not started (--fail-fast)";
    char took[64];
    std::snprintf(took, sizeof took, " in %.1f s", reporter.elapsed());
    summary += took;
    if (!failed.empty()) summary += ": failed " + names;
    reporter.line(summary);
    if (a.json) {
        json s;
        s["summary"] = true;
        s["baked"] = baked;
        s["skipped"] = skipped;
        s["notStarted"] = not_started;
        s["failed"] = json::array();
        for (const Job* j : failed) s["failed"].push_back(j->given);
        s["seconds"] = reporter.elapsed();
        std::cout << s.dump() << "\n" << std::flush;
    }
    return failed.empty() && not_started == 0 ? kExitOk : kExitSomeFailed;
}

}  // namespace texstitch::app
