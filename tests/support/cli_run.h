// Runs the texstitch executable (TEXSTITCH_EXE, a compile definition of the test_cli target) as a
// user would, for the command-line tests: one shell command, its exit code and both outputs.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "support/temp_dir.h"

namespace texstitch::test {

struct CliResult {
    int code = -1;
    std::string out, err;
};

// `texstitch ARGS`, stdin from /dev/null, stdout and stderr captured through files in `scratch`;
// `env` (e.g. "VAR=1 ") is prepended to the command. A child killed by a signal gives code -1
// (the shell reports 128 + the signal for its own children).
inline CliResult run_cli(const std::string& args, const TempDir& scratch,
                         const std::string& env = "") {
    const std::string out = scratch.file("stdout.txt"), err = scratch.file("stderr.txt");
    const std::string cmd = env + std::string(TEXSTITCH_EXE) + " " + args + " >" + out + " 2>" +
                            err + " </dev/null";
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream o(out), e(err);
    std::stringstream so, se;
    so << o.rdbuf();
    se << e.rdbuf();
    r.out = so.str();
    r.err = se.str();
    return r;
}

// A path quoted for the shell.
inline std::string shell_quote(const std::string& s) {
    return "'" + s + "'";
}

}  // namespace texstitch::test
