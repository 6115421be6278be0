#include "image_compare.h"

#include <cstdlib>
#include <filesystem>

#include "texstitch/io/image_io.h"

namespace texstitch::test {

CompareResult compare_with_baseline(const Image& actual, const std::string& baseline_path,
                                    const std::string& output_dir, const std::string& name,
                                    int threshold, double max_fraction) {
    CompareResult r;
    std::filesystem::create_directories(output_dir);
    io::ImageFileInfo png;
    png.file_type = "uint8";
    const std::string actual_path =
        (std::filesystem::path(output_dir) / (name + ".actual.png")).string();
    Image baseline;
    io::ImageFileInfo info;
    if (!std::filesystem::exists(baseline_path)) {
        io::write_image_atomic(actual_path, actual, png);
        r.message = "no baseline at " + baseline_path + "; wrote " + actual_path +
                    " (look at it before adopting it)";
        return r;
    }
    const std::string err = io::read_image(baseline_path, &baseline, &info);
    if (!err.empty() || baseline.width != actual.width || baseline.height != actual.height ||
        baseline.channels != 4) {
        io::write_image_atomic(actual_path, actual, png);
        r.message =
            "baseline " + baseline_path + " unreadable or of another size; wrote " + actual_path;
        return r;
    }
    Image diff = actual;
    std::size_t over = 0;
    const std::size_t n = static_cast<std::size_t>(actual.width) * actual.height;
    for (std::size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (int c = 0; c < 4; ++c)
            worst = std::max(
                worst, std::abs(int(actual.pixels[i * 4 + c]) - int(baseline.pixels[i * 4 + c])));
        const bool bad = worst > threshold;
        over += bad ? 1 : 0;
        const std::uint8_t v = static_cast<std::uint8_t>(std::min(255, worst * 8));
        diff.pixels[i * 4 + 0] = bad ? 255 : v;
        diff.pixels[i * 4 + 1] = bad ? 0 : v;
        diff.pixels[i * 4 + 2] = bad ? 0 : v;
        diff.pixels[i * 4 + 3] = 255;
    }
    const double fraction = static_cast<double>(over) / static_cast<double>(n);
    r.ok = fraction <= max_fraction;
    r.message = std::to_string(over) + " of " + std::to_string(n) + " pixels differ by more than " +
                std::to_string(threshold) + "/255 (allowed fraction " +
                std::to_string(max_fraction) + ")";
    if (!r.ok) {
        io::write_image_atomic(actual_path, actual, png);
        io::write_image_atomic((std::filesystem::path(output_dir) / (name + ".diff.png")).string(),
                               diff, png);
        r.message += "; wrote " + actual_path + " and the diff beside it";
    }
    return r;
}

}  // namespace texstitch::test
