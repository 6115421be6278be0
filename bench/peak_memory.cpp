// Peak memory of one stitch of a 2048^2 detail into a 4096^2 texture on the 106k-triangle cloth,
// against the target "under 3x the decoded size of the textures involved, plus the mesh".
// Reports getrusage's peak resident set, minus the resident set before any work started.
#include <sys/resource.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "synthetic.h"
#include "texstitch/stitch.h"

using namespace texstitch;

static double rss_mib() {
    std::ifstream f("/proc/self/statm");
    long pages = 0, resident = 0;
    f >> pages >> resident;
    return static_cast<double>(resident) * 4096.0 / (1024.0 * 1024.0);
}

static double peak_mib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

int main() {
    const double base = rss_mib();
    const Scene scene = bench::cloth(230, 4096);
    std::size_t mesh_bytes = 0;
    for (const Primitive& p : scene.primitives) {
        mesh_bytes += p.positions.size() * sizeof(glm::vec3) * 2 +
                      p.uv_sets[0].size() * sizeof(glm::vec2) +
                      p.indices.size() * sizeof(std::uint32_t);
    }
    std::vector<Image> images{bench::random_rgba(4096, 4096, 2)};
    const Image detail_image = bench::random_rgba(2048, 2048, 1);
    const double textures = (static_cast<double>(images[0].pixels.size()) +
                             static_cast<double>(detail_image.pixels.size())) /
                            (1024.0 * 1024.0);
    {
        Stitcher stitcher(scene);
        DetailPyramid detail;
        prepare_detail(detail_image, true, &detail);
        StitchLayer layer;
        layer.detail = &detail;
        layer.box = bench::box({0.0f, 0.0f, 0.1f}, {0.5f, 0.5f, 0.4f});
        const StackReport r = stitcher.apply(images, {layer});
        std::printf("texels written: %zu, padded: %zu\n", r.stitches[0].texels_written,
                    r.texels_padded);
    }
    const double peak = peak_mib() - base;
    const double mesh = static_cast<double>(mesh_bytes) / (1024.0 * 1024.0);
    const double budget = 3.0 * textures + mesh;
    std::printf("decoded textures involved: %.1f MiB (4096^2 RGBA8 target + 2048^2 RGBA8 detail)\n",
                textures);
    std::printf("mesh: %.1f MiB\n", mesh);
    std::printf("peak resident growth: %.1f MiB, budget 3 x textures + mesh = %.1f MiB: %s\n", peak,
                budget, peak < budget ? "within" : "OVER");
    return peak < budget ? 0 : 1;
}
