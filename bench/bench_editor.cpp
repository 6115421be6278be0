// Editor frame time and the latency from a cube change to the updated preview, measured through
// the whole editor (ImGui, the live re-stitch, the texture upload and the GL drawing, finished
// with glFinish) in an OSMesa context: llvmpipe rasterises on the CPU, so the GL share here is
// far above what a GPU takes, and the stitch share is reported on its own.
//
//   bench_editor [frames]
//
// The workload is the bundled Cesium Man sample with its base-colour texture scaled to 2048^2
// and 4096^2 (the detail sizes stay), a drag of the chest rose by a small step every frame.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <imgui.h>

#include "editor/editor.h"
#include "support/osmesa_context.h"
#include "support/temp_dir.h"
#include "texstitch/io/image_io.h"

namespace fs = std::filesystem;
using namespace texstitch;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// The sample with its texture resampled (nearest) to size x size.
std::string make_workload(const std::string& dir, int size) {
    const std::string sample = TEXSTITCH_SOURCE_DIR "/resources/samples/cesium-man";
    fs::create_directories(dir + "/model");
    fs::copy(sample + "/details", dir + "/details", fs::copy_options::recursive);
    fs::copy_file(sample + "/model/CesiumMan.gltf", dir + "/model/CesiumMan.gltf");
    fs::copy_file(sample + "/model/CesiumMan_data.bin", dir + "/model/CesiumMan_data.bin");
    fs::copy_file(sample + "/tattoo.json", dir + "/tattoo.json");
    Image src, big;
    io::ImageFileInfo info;
    if (!io::read_image(sample + "/model/CesiumMan_img0.jpg", &src, &info).empty()) return "";
    big = src;
    big.width = big.height = size;
    const std::size_t px = pixel_bytes(src);
    big.pixels.resize(static_cast<std::size_t>(size) * size * px);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const std::size_t s =
                (static_cast<std::size_t>(y * src.height / size) * src.width + x * src.width / size) * px;
            std::copy_n(&src.pixels[s], px, &big.pixels[(static_cast<std::size_t>(y) * size + x) * px]);
        }
    if (!io::write_image_atomic(dir + "/model/CesiumMan_img0.jpg", big, info).empty()) return "";
    return dir + "/tattoo.json";
}

}  // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::max(5, std::atoi(argv[1])) : 40;
    test::OffscreenContext ctx(1600, 1000);
    if (!ctx.ok()) {
        std::fprintf(stderr, "bench_editor: %s\n", ctx.error().c_str());
        return 1;
    }
    std::printf("%-6s %-28s %10s %10s %10s\n", "size", "measure", "median ms", "stitch ms",
                "upload ms");
    for (int size : {2048, 4096}) {
        test::TempDir tmp;
        const std::string project = make_workload(tmp.path(), size);
        if (project.empty()) return 1;
        editor::Editor ed;
        if (!ed.init().empty()) return 1;
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(1600, 1000);
        io.DeltaTime = 1.0f / 60.0f;
        io.MousePos = ImVec2(-1, -1);
        ed.frame();
        if (!ed.open(project).empty()) return 1;
        ed.select(0);
        for (int i = 0; i < 5; ++i) ed.frame();
        std::vector<double> idle;
        for (int i = 0; i < frames; ++i) {
            ed.frame();
            idle.push_back(ed.stats().frame_ms);
        }
        std::vector<double> latency, stitch, upload;
        for (int i = 0; i < frames; ++i) {
            io::Project p = ed.document().project();
            p.stitches[0].box.center.x += (i % 2 ? -1.0f : 1.0f) * 0.004f;  // a drag's step
            ed.document().edit(std::move(p), i == 0);
            ed.frame();  // the change, the re-stitch and the upload all land in this frame
            latency.push_back(ed.stats().frame_ms);
            stitch.push_back(ed.stats().stitch_ms);
            upload.push_back(ed.stats().upload_ms);
        }
        std::printf("%-6d %-28s %10.1f %10s %10s\n", size, "idle frame", median(idle), "-", "-");
        std::printf("%-6d %-28s %10.1f %10.1f %10.1f\n", size, "change -> updated preview",
                    median(latency), median(stitch), median(upload));
    }
    return 0;
}
