// Editor frame time and the latency from a cube change to the updated preview, measured through
// the whole editor (ImGui, the live re-stitch, the texture upload and the GL drawing, finished
// with glFinish) in an OSMesa context: llvmpipe rasterises on the CPU, so the GL share here is
// far above what a GPU takes, and the stitch share is reported on its own.
//
//   bench_editor [frames]
//
// The workload is the bundled Cesium Man sample with its base-colour texture scaled to 2048^2
// and 4096^2 (the details stay as they are). Measured:
//   idle frame           nothing changes
//   exact change         the chest rose moved by a drag's step through the project, re-stitched
//                        exactly in that frame
//   drag frame           a real drag of the rose's move handle, one pixel a frame, through
//                        ImGuiIO: at 4096^2 the editor shows the reduced-resolution draft
//   release              the frame the button comes up: the exact re-stitch of the drag's end
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "editor/editor.h"
#include "support/osmesa_context.h"
#include "support/scaled_sample.h"
#include "support/temp_dir.h"

using namespace texstitch;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Series {
    std::vector<double> frame, stitch, upload;
    void add(const editor::FrameStats& s) {
        frame.push_back(s.frame_ms);
        stitch.push_back(s.stitch_ms);
        upload.push_back(s.upload_ms);
    }
};

void print(int size, const char* what, const Series& s) {
    std::printf("%-6d %-22s %10.1f %10.1f %10.1f\n", size, what, median(s.frame), median(s.stitch),
                median(s.upload));
}

}  // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::max(5, std::atoi(argv[1])) : 40;
    test::OffscreenContext ctx(1600, 1000);
    if (!ctx.ok()) {
        std::fprintf(stderr, "bench_editor: %s\n", ctx.error().c_str());
        return 1;
    }
    std::printf("%-6s %-22s %10s %10s %10s\n", "size", "frame", "median ms", "stitch ms",
                "upload ms");
    for (int size : {2048, 4096}) {
        test::TempDir tmp;
        const std::string project = test::make_scaled_sample(tmp.path(), size);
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

        Series idle, exact, drag, release;
        for (int i = 0; i < frames; ++i) {
            ed.frame();
            idle.add(ed.stats());
        }
        for (int i = 0; i < frames; ++i) {
            io::Project p = ed.document().project();
            p.stitches[0].box.center.x += (i % 2 ? -1.0f : 1.0f) * 0.004f;
            ed.document().edit(std::move(p), i == 0);
            ed.frame();  // the change, the re-stitch and the upload all land in this frame
            exact.add(ed.stats());
        }
        for (int round = 0; round < 3; ++round) {
            const auto g =
                editor::gizmo_geometry(editor::GizmoMode::Translate,
                                       ed.document().project().stitches[0].box, ed.gizmo_view());
            if (!g) return 1;
            const engine::Viewport v = ed.viewport();
            const glm::vec2 grab =
                glm::floor(g->centre + 0.7f * (g->ends[0] - g->centre) +
                           glm::vec2(static_cast<float>(v.x), static_cast<float>(v.y)));
            io.MousePos = ImVec2(grab.x, grab.y);
            ed.frame();
            io.MouseDown[0] = true;
            ed.frame();
            for (int i = 1; i <= frames / 3; ++i) {
                io.MousePos = ImVec2(grab.x + static_cast<float>(round % 2 ? -i : i), grab.y);
                ed.frame();
                if (ed.stats().restitched) drag.add(ed.stats());
            }
            io.MouseDown[0] = false;
            ed.frame();
            release.add(ed.stats());
            ed.frame();
        }
        print(size, "idle", idle);
        print(size, "exact change", exact);
        print(size, ed.document().draft_scale() > 1 ? "drag (draft)" : "drag (exact)", drag);
        print(size, "release (exact)", release);
    }
    return 0;
}
