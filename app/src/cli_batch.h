// texstitch app: `texstitch bake A.json B.json ... -o OUT_ROOT` (or --list FILE), many projects
// in one run (docs/command-line.md, "Many projects"). Each project's textures go to
// OUT_ROOT/<project file stem>/; --jobs projects bake at once within --memory-budget; the models,
// textures and details several projects use are decoded once (shared_inputs.h); one failed
// project never stops the others. A farm task takes its part of the list with --slice or
// --range (docs/farm.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli_args.h"

namespace texstitch::app {

// Exit code of a batch in which some project failed or was not started (--fail-fast); the
// summary names them.
inline constexpr int kExitSomeFailed = 4;

// Runs a batch (args.is_batch()). Returns the process exit code.
int run_batch(const BakeArgs& args);

// The project paths of a --list file: one a line, surrounding blanks trimmed, empty lines and
// lines starting with '#' skipped, a relative path taken from the list file's folder. "" or a
// one-line error naming the file.
std::string read_project_list(const std::string& list_path, std::vector<std::string>* out);

// "" if every project's file stem (its name without the extension) is its own, else the error
// naming the first two projects that share one.
std::string check_stems(const std::vector<std::string>& projects);

// The positions (0-based) a farm task takes from a list of n projects: with --slice I/N the I-th
// of N contiguous runs, the first n % N of them one longer; with --range A-B positions A-1 to B-1
// (clipped to the list); otherwise all. Every position is in exactly one slice of a given N.
std::vector<std::size_t> select_projects(std::size_t n, const BatchArgs& batch);

// The progress line on a terminal, `width` characters of bar:
// "[#######.............] 7/20 projects  elapsed 0:03  left 0:06" ("left --:--" before the first
// project is done).
std::string progress_line(std::size_t done, std::size_t total, double elapsed_seconds, int width);

// Half the machine's physical memory, in bytes (the default --memory-budget).
std::uint64_t default_memory_budget();

}  // namespace texstitch::app
