// The bundled Cesium Man sample copied into a folder with its base-colour texture resampled
// (nearest) to size x size, for the editor's large-texture tests and benchmark.
#pragma once

#include <string>

namespace texstitch::test {

// Writes the copy into `dir`; returns the path of its project file, or "" on failure.
std::string make_scaled_sample(const std::string& dir, int size);

}  // namespace texstitch::test
