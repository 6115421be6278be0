// Screenshot comparison the filament / f3d way: fixed size, a stated tolerance, the actual and a
// diff image written on failure, and a missing baseline written out (and reported as a failure).
#pragma once

#include <string>

#include "texstitch/types.h"

namespace texstitch::test {

struct CompareResult {
    bool ok = false;
    std::string message;
};

// Passes when at most `max_fraction` of the pixels differ from the baseline by more than
// `threshold` (0..255) in any channel. Outputs go to `output_dir` as NAME.actual.png and
// NAME.diff.png; a missing baseline is written as NAME.actual.png and fails.
CompareResult compare_with_baseline(const Image& actual, const std::string& baseline_path,
                                    const std::string& output_dir, const std::string& name,
                                    int threshold, double max_fraction);

}  // namespace texstitch::test
