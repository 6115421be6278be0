// A fault sweep over one writer, in-process: the writer runs once per injected fault (io's
// WriteFault: failing after a byte, before the fsync, before the rename, and dying at each of
// those points in a forked child) and per write it makes (skip 0, 1, ...), and after each run
// every destination must hold either its old bytes or its complete new bytes (those a fault-free
// run writes), with no temporary left by a failed write. A temporary left by a write that died is
// removed by the next write once it is old. The caller checks how many writes the sweep saw.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "texstitch/io/files.h"

namespace texstitch::test {

using FileBytes = std::map<std::string, std::vector<std::uint8_t>>;  // path -> bytes ("" absent)

using Normalize = std::function<std::vector<std::uint8_t>(const std::vector<std::uint8_t>&)>;

inline FileBytes snapshot(const std::vector<std::string>& paths, const Normalize& normalize = {}) {
    FileBytes out;
    for (const std::string& p : paths) {
        std::vector<std::uint8_t> b;
        std::error_code ec;
        if (std::filesystem::exists(p, ec)) io::read_file(p, &b);
        out[p] = normalize ? normalize(b) : b;
    }
    return out;
}

// Hidden files with ".tmp-" in their names, anywhere under `dir`.
inline std::vector<std::string> hidden_temps(const std::string& dir) {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (!n.empty() && n[0] == '.' && n.find(".tmp-") != std::string::npos)
            out.push_back(e.path().string());
    }
    return out;
}

inline void age_files(const std::vector<std::string>& paths) {
    const auto long_ago = std::filesystem::file_time_type::clock::now() - std::chrono::hours(1);
    for (const std::string& p : paths) std::filesystem::last_write_time(p, long_ago);
}

// Each destination is its old bytes or its new ones; returns how many are new.
inline int expect_old_or_new(const FileBytes& old_files, const FileBytes& new_files,
                             const std::string& what, const Normalize& normalize = {}) {
    int fresh = 0;
    for (const auto& [path, now] : snapshot([&] {
             std::vector<std::string> p;
             for (const auto& kv : old_files) p.push_back(kv.first);
             return p;
         }(), normalize)) {
        const bool is_old = now == old_files.at(path), is_new = now == new_files.at(path);
        EXPECT_TRUE(is_old || is_new) << what << ": " << path << " is neither the old file nor the new one";
        fresh += is_new && !is_old;
    }
    return fresh;
}

struct SweepResult {
    int writes = -1;  // how many writes the writer made (faults that fired before it ran clean)
};

// `put_old` puts the old files in place (or removes them); `write` runs the writer and returns
// its error. `dir` holds every destination (temporaries are looked for under it). `normalize`,
// when given, maps a file's bytes before they are compared (a recovery file's time stamp).
// `also_abort` off skips the dying kinds (they fork; a writer that uses a thread pool cannot).
inline SweepResult sweep_write_faults(const std::string& dir, const std::vector<std::string>& dests,
                                      const std::function<void()>& put_old,
                                      const std::function<std::string()>& write,
                                      bool also_abort = true, const Normalize& normalize = {}) {
    using Kind = io::WriteFault::Kind;
    SweepResult result;
    put_old();
    const FileBytes old_files = snapshot(dests, normalize);
    io::set_write_fault({});
    EXPECT_EQ(write(), "");
    const FileBytes new_files = snapshot(dests, normalize);
    for (const auto& [path, bytes] : new_files)
        EXPECT_NE(bytes, old_files.at(path)) << path << ": the sweep needs old and new to differ";
    std::vector<io::WriteFault> faults;
    for (Kind k : {Kind::fail_after_bytes, Kind::fail_before_fsync, Kind::fail_before_rename}) {
        faults.push_back({k, 0, 0, 0});
        if (k == Kind::fail_after_bytes) faults.push_back({k, 100, 0, 0});
    }
    if (also_abort)
        for (Kind k : {Kind::abort_after_bytes, Kind::abort_before_fsync, Kind::abort_before_rename})
            faults.push_back({k, 100, 0, 0});
    for (io::WriteFault f : faults) {
        const bool abort = f.kind == Kind::abort_after_bytes || f.kind == Kind::abort_before_fsync ||
                           f.kind == Kind::abort_before_rename;
        for (f.skip = 0; f.skip < 64; ++f.skip) {
            const std::string what = "fault " + std::to_string(static_cast<int>(f.kind)) + " skip " +
                                     std::to_string(f.skip);
            put_old();
            bool fired = false;
            if (!abort) {
                io::set_write_fault(f);
                const std::string err = write();
                fired = io::write_faults_fired() > 0;
                io::set_write_fault({});
                if (fired) {
                    EXPECT_NE(err, "") << what;
                }
                EXPECT_TRUE(hidden_temps(dir).empty()) << what << ": a failed write left a temporary";
            } else {
                const pid_t pid = fork();
                if (pid == 0) {
                    io::set_write_fault(f);
                    _exit(write().empty() ? 0 : 1);
                }
                int status = 0;
                waitpid(pid, &status, 0);
                fired = WIFSIGNALED(status);
                if (!fired) {
                    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << what;
                }
            }
            expect_old_or_new(old_files, new_files, what, normalize);
            if (!fired) {
                EXPECT_EQ(expect_old_or_new(old_files, new_files, what, normalize),
                          static_cast<int>(dests.size()))
                    << what << ": a fault-free run must write every file";
                if (result.writes < 0) result.writes = f.skip;
                EXPECT_EQ(f.skip, result.writes) << what << ": every fault must see the same writes";
                break;
            }
            if (abort) {
                // Only temporaries of our own name were left, and the next run cleans them once
                // they are old, finishing every file.
                const std::vector<std::string> temps = hidden_temps(dir);
                for (const std::string& t : temps) {
                    bool ours = false;
                    for (const std::string& d : dests)
                        ours = ours || io::is_temp_name_for(
                                           d, std::filesystem::path(t).filename().string());
                    EXPECT_TRUE(ours) << t;
                }
                age_files(temps);
                EXPECT_EQ(write(), "") << what;
                EXPECT_TRUE(hidden_temps(dir).empty()) << what << ": stale temporaries stayed";
                EXPECT_EQ(expect_old_or_new(old_files, new_files, what, normalize),
                          static_cast<int>(dests.size()));
            }
        }
    }
    return result;
}

}  // namespace texstitch::test
