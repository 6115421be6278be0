// texstitch io: small file helpers shared by the loaders and writers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace texstitch::io {

// Reads a whole file; returns "" or "NAME: reason".
std::string read_file(const std::string& path, std::vector<std::uint8_t>* out,
                      std::uint64_t max_bytes = 2ull << 30);

// THE write path: every file texstitch writes (textures, the model copy and its buffers and
// images, projects, recovery files, screenshots) goes through here. The bytes go to a hidden
// temporary file of our own beside `path` (temp_path_beside), are flushed to disk (fsync), and
// the temporary is renamed over `path`; the folder is synced after the rename. On any failure
// the temporary is removed and `path` is untouched: whoever reads `path` sees either the previous
// file, byte for byte, or the complete new one. Before writing, stale temporaries of this same
// destination (ours by their name, and older than kStaleTempAge) are removed: what a killed
// write left behind. Returns "" or "PATH: reason".
std::string write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

// A unique temporary path beside `path` that keeps its extension ("dir/.name.tmp-1234-1.png":
// a dot, the stem, ".tmp-", the process id, "-", a counter, the extension).
std::string temp_path_beside(const std::string& path);

// True when `file_name` (no folder) is a temporary name temp_path_beside makes for `path`.
bool is_temp_name_for(const std::string& path, const std::string& file_name);

// Removes the temporaries of `path` (is_temp_name_for) last written more than `min_age_seconds`
// ago; other files, and younger temporaries (a write in progress elsewhere), are left alone.
// Returns how many were removed.
int remove_stale_temps(const std::string& path, double min_age_seconds);
constexpr double kStaleTempAge = 600;  // ten minutes: no single write takes that long

// Test hook: a fault injected into write_file_atomic, so tests can prove that every writer leaves
// the old file or the complete new one whatever happens mid-write. `skip` writes go through
// untouched, the next one faults, and later ones go through again. "Abort" kinds end the
// process at once (SIGKILL: no clean-up), as a crash or a kill would. `slow_ms` sleeps that
// long after each 64 KiB chunk (every write, for the kill test). Set in-process with
// set_write_fault, or for a whole process by the environment variable
// TEXSTITCH_TEST_WRITE_FAULT (parse_write_fault's syntax), read at the first write.
struct WriteFault {
    enum class Kind {
        none,
        fail_after_bytes,   // the write() of byte `bytes` onwards fails
        abort_after_bytes,  // the process dies once `bytes` bytes are in the temporary
        fail_before_fsync,
        abort_before_fsync,
        fail_before_rename,
        abort_before_rename,
    };
    Kind kind = Kind::none;
    std::uint64_t bytes = 0;
    int skip = 0;
    int slow_ms = 0;
};
void set_write_fault(const WriteFault& fault);
// How many faults have fired in this process since the last set_write_fault.
int write_faults_fired();
// "fail-after:N", "abort-after:N", "fail-before-fsync", "abort-before-fsync",
// "fail-before-rename", "abort-before-rename", "none", optionally followed by ",skip:K" and/or
// ",slow:MS". Returns "" or what is wrong.
std::string parse_write_fault(const std::string& spec, WriteFault* out);

// Same file (after resolving links), for refusing to write over inputs.
bool same_file(const std::string& a, const std::string& b);

// A glTF uri's percent-escapes decoded ("my%20file.png" -> "my file.png"); others kept.
std::string uri_decode(const std::string& uri);

std::string file_name(const std::string& path);        // "dir/a.png" -> "a.png"
std::string lower_extension(const std::string& path);  // ".png"

}  // namespace texstitch::io
