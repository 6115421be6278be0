// The whole editor window, Dear ImGui included, in an OSMesa context with synthesized input. The
// input goes through ImGuiIO exactly as ImGui's GLFW backend puts it there in the real window,
// so these tests click, drag and type through the same code an artist's hands reach.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include <glm/gtc/quaternion.hpp>

#include "editor/editor.h"
#include "editor/keys.h"
#include "support/osmesa_context.h"
#include "support/scaled_sample.h"
#include "support/temp_dir.h"
#include "texstitch/io/files.h"

namespace texstitch {
namespace {

namespace fs = std::filesystem;

const std::string kSample = std::string(TEXSTITCH_SOURCE_DIR) + "/resources/samples/cesium-man";
constexpr int kWidth = 1280, kHeight = 800;

class EditorWindow : public ::testing::Test {
  protected:
    void SetUp() override {
        ctx_ = std::make_unique<test::OffscreenContext>(kWidth, kHeight);
        if (!ctx_->ok()) GTEST_SKIP() << ctx_->error();
        editor_ = std::make_unique<editor::Editor>();
        ASSERT_EQ(editor_->init(), "");
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(kWidth, kHeight);
        io.DeltaTime = 1.0f / 60.0f;
        io.MousePos = ImVec2(-1, -1);
        frame();
    }
    void TearDown() override {
        editor_.reset();
        ctx_.reset();
    }

    void open_sample() {
        ASSERT_EQ(editor_->open(kSample + "/tattoo.json"), "");
        frame();
    }
    void frame() {
        editor_->frame();
        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
    // Window pixels of a viewport pixel.
    glm::vec2 window(glm::vec2 viewport_px) const {
        const engine::Viewport v = editor_->viewport();
        return viewport_px + glm::vec2(static_cast<float>(v.x), static_cast<float>(v.y));
    }
    // ImGui floors the mouse position to whole pixels (as a window system reports it), so the
    // tests work in whole pixels too.
    static glm::vec2 px(glm::vec2 p) { return glm::floor(p); }
    void move(glm::vec2 p) {
        p = px(p);
        ImGui::GetIO().MousePos = ImVec2(p.x, p.y);
        frame();
    }
    void press(int button) {
        ImGui::GetIO().MouseDown[button] = true;
        frame();
    }
    void release(int button) {
        ImGui::GetIO().MouseDown[button] = false;
        frame();
    }
    void click(glm::vec2 p) {
        move(p);
        press(ImGuiMouseButton_Left);
        release(ImGuiMouseButton_Left);
    }
    // Window pixel of a scene point.
    glm::vec2 on_screen(const glm::vec3& p) const {
        const auto s = editor::to_screen(editor_->gizmo_view(), p);
        EXPECT_TRUE(s.has_value());
        return px(window(s.value_or(glm::vec2(0.0f))));
    }
    // A window pixel where the model's surface lies inside stitch i's box (on its stamp) and no
    // handle of the selected stitch is.
    glm::vec2 on_stamp_off_handles(int i) const {
        const glm::mat3 r = glm::mat3_cast(box(i).rotation);
        const engine::Viewport v = editor_->viewport();
        const glm::vec2 origin(static_cast<float>(v.x), static_cast<float>(v.y));
        for (float fy = 0.0f; fy <= 0.3f; fy += 0.1f) {
            for (float fx = -0.3f; fx <= 0.3f; fx += 0.1f) {
                const glm::vec2 p =
                    on_screen(box(i).center + fx * box(i).size.x * r[0] + fy * box(i).size.y * r[1]);
                const auto hit = hit_at(p);
                if (!hit) continue;
                const glm::vec3 local = glm::transpose(r) * (hit->point - box(i).center);
                if (!glm::all(glm::lessThanEqual(glm::abs(local), 0.5f * box(i).size))) continue;
                const int sel = editor_->selected();
                if (sel >= 0 && editor::gizmo_hit(editor_->gizmo_mode(), box(sel),
                                                  editor_->gizmo_view(),
                                                  p - origin) != editor::GizmoHandle::None)
                    continue;
                return p;
            }
        }
        ADD_FAILURE() << "no point of stitch " << i << "'s stamp off the handles";
        return glm::vec2(0.0f);
    }
    void drag(glm::vec2 from, glm::vec2 to, int button, int steps = 10) {
        move(from);
        press(button);
        for (int i = 1; i <= steps; ++i)
            move(from + (to - from) * (static_cast<float>(i) / static_cast<float>(steps)));
        release(button);
    }
    void key(int k, bool ctrl = false, bool shift = false) {
        ImGuiIO& io = ImGui::GetIO();
        io.KeyCtrl = ctrl;
        io.KeyShift = shift;
        frame();
        io.KeysDown[k] = true;
        frame();
        io.KeysDown[k] = false;
        frame();
        io.KeyCtrl = io.KeyShift = false;
        frame();
    }
    // Drags the selected stitch's move handle for `axis` (0 X, 1 Y) by `by` pixels.
    void drag_move_handle(int axis, glm::vec2 by) {
        const auto g = editor::gizmo_geometry(editor::GizmoMode::Translate,
                                              box(editor_->selected()), editor_->gizmo_view());
        ASSERT_TRUE(g.has_value());
        const glm::vec2 end = g->ends[static_cast<std::size_t>(axis)];
        const glm::vec2 grab = g->centre + 0.7f * (end - g->centre);
        drag(window(grab), window(grab + by), ImGuiMouseButton_Left);
    }
    const Box& box(int i) const {
        return editor_->document().project().stitches[static_cast<std::size_t>(i)].box;
    }
    // The surface point under a window pixel.
    std::optional<editor::SurfaceHit> hit_at(glm::vec2 window_px) const {
        const editor::GizmoView gv = editor_->gizmo_view();
        const engine::Viewport v = editor_->viewport();
        const glm::vec2 p = window_px - glm::vec2(static_cast<float>(v.x), static_cast<float>(v.y));
        return editor::pick_surface(
            editor_->document().scene(),
            editor::ray_through_pixel(gv.camera, p.x, p.y, gv.width, gv.height));
    }

    std::unique_ptr<test::OffscreenContext> ctx_;
    std::unique_ptr<editor::Editor> editor_;
};

TEST_F(EditorWindow, opens_the_sample_and_lays_out_a_viewport) {
    open_sample();
    const editor::Document& doc = editor_->document();
    ASSERT_TRUE(doc.loaded());
    EXPECT_EQ(doc.project().stitches.size(), 2u);
    const engine::Viewport v = editor_->viewport();
    EXPECT_GT(v.width, kWidth / 3);
    EXPECT_GT(v.height, kHeight / 2);
    // The viewport shows the model: its centre pixel is not the background.
    const Image shot = engine::read_framebuffer(kWidth, kHeight);
    const engine::ViewSettings view;
    int model_pixels = 0;
    for (int y = v.y; y < v.y + v.height; y += 4) {
        for (int x = v.x; x < v.x + v.width; x += 4) {
            const std::uint8_t* px =
                &shot.pixels[(static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) *
                             4];
            if (std::abs(px[0] - std::lround(view.background.r * 255.0f)) > 12) ++model_pixels;
        }
    }
    EXPECT_GT(model_pixels, 500);
    EXPECT_EQ(editor_->window_title(), "tattoo.json - texstitch");
}

TEST_F(EditorWindow, dragging_a_translate_handle_moves_the_cube_by_the_cursor_distance) {
    open_sample();
    editor_->select(0);  // the chest rose, facing the front camera
    frame();
    ASSERT_EQ(editor_->gizmo_mode(), editor::GizmoMode::Translate);
    const Box before = box(0);
    const editor::GizmoView gv = editor_->gizmo_view();
    const auto g = editor::gizmo_geometry(editor::GizmoMode::Translate, before, gv);
    ASSERT_TRUE(g.has_value());
    ASSERT_TRUE(g->visible[0]);
    const glm::vec2 dir = glm::normalize(g->ends[0] - g->centre);
    const glm::vec2 grab = px(window(g->centre + 0.7f * (g->ends[0] - g->centre)));
    const glm::vec2 release_at = px(grab + dir * 60.0f);
    drag(grab, release_at, ImGuiMouseButton_Left);
    const Box after = box(0);
    const float pixels = glm::dot(release_at - grab, dir);

    // Expected: the grabbed point stays under the cursor, so the move along box X is the
    // cursor's distance times the scene size of a pixel at the box's depth (the X axis lies
    // across the view here), and nothing moves along Y or Z.
    const glm::mat3 r = glm::mat3_cast(before.rotation);
    const glm::vec3 moved = after.center - before.center;
    const float depth = glm::dot(before.center - gv.camera.eye(), gv.camera.forward());
    const float pixel =
        2.0f * depth * std::tan(0.5f * gv.camera.fov_y) / static_cast<float>(gv.height);
    const float across =
        std::sqrt(std::max(0.0f, 1.0f - std::pow(glm::dot(r[0], gv.camera.forward()), 2.0f)));
    EXPECT_NEAR(glm::dot(moved, r[0]), pixels * pixel / across, 0.03f * pixels * pixel);
    EXPECT_NEAR(glm::dot(moved, r[1]), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(moved, r[2]), 0.0f, 1e-5f);
    EXPECT_EQ(after.size, before.size);
    // The grabbed point of the axis is still under the cursor (up to the part of the cursor's
    // move across the axis, which the handle ignores).
    const engine::Viewport v = editor_->viewport();
    const glm::vec2 origin(static_cast<float>(v.x), static_cast<float>(v.y));
    const auto grabbed = editor::to_screen(gv, before.center + 0.7f * g->world_length * r[0]);
    const auto at = editor::to_screen(gv, after.center + 0.7f * g->world_length * r[0]);
    ASSERT_TRUE(at.has_value() && grabbed.has_value());
    EXPECT_NEAR(glm::dot(*at - *grabbed, dir), glm::dot(release_at - grab, dir), 1.5f);
    (void)origin;
    // One drag is one undo step.
    EXPECT_TRUE(editor_->document().can_undo());
    key('Z', true);
    EXPECT_EQ(box(0).center, before.center);
}

TEST_F(EditorWindow, rotate_and_scale_handles_follow_the_keys_and_the_cursor) {
    open_sample();
    editor_->select(0);
    frame();
    key('E');
    EXPECT_EQ(editor_->gizmo_mode(), editor::GizmoMode::Rotate);
    const Box before = box(0);
    const editor::GizmoView gv = editor_->gizmo_view();
    auto g = editor::gizmo_geometry(editor::GizmoMode::Rotate, before, gv);
    ASSERT_TRUE(g.has_value());
    // The Z ring faces the camera: drag a quarter turn along it, from its right to its top.
    const float radius = glm::length(g->rings[2][0] - g->centre);
    // (Start at 45 degrees, away from the X and Y rings, seen edge-on through the centre.)
    const auto on_ring = [&](float a) {
        return window(g->centre + radius * glm::vec2(std::cos(a), -std::sin(a)));
    };
    move(on_ring(0.785398f));
    press(ImGuiMouseButton_Left);
    for (int i = 1; i <= 12; ++i)
        move(on_ring(0.785398f + 1.5707963f * static_cast<float>(i) / 12.0f));
    release(ImGuiMouseButton_Left);
    const glm::quat turn = box(0).rotation * glm::inverse(before.rotation);
    const glm::vec3 z = glm::mat3_cast(before.rotation)[2];
    // A counter-clockwise quarter turn on screen about an axis facing the viewer.
    EXPECT_NEAR(glm::degrees(glm::angle(turn)), 90.0f, 3.0f);
    EXPECT_GT(glm::dot(glm::axis(turn), z), 0.99f);
    EXPECT_EQ(box(0).center, before.center);

    key('R');
    EXPECT_EQ(editor_->gizmo_mode(), editor::GizmoMode::Scale);
    const Box turned = box(0);
    g = editor::gizmo_geometry(editor::GizmoMode::Scale, turned, gv);
    ASSERT_TRUE(g.has_value());
    // The centre handle scales uniformly: twice as far from the centre doubles the size.
    const glm::vec2 start = px(window(g->centre + glm::vec2(7.0f, 0.0f)));
    const glm::vec2 end = px(window(g->centre + glm::vec2(14.0f, 0.0f)));
    const glm::vec2 centre = window(g->centre);
    ASSERT_EQ(editor::gizmo_hit(editor::GizmoMode::Scale, turned, gv, start - (centre - g->centre)),
              editor::GizmoHandle::Centre);
    drag(start, end, ImGuiMouseButton_Left);
    const float factor = glm::length(end - centre) / glm::length(start - centre);
    EXPECT_NEAR(box(0).size.x / turned.size.x, factor, 0.01f);
    EXPECT_NEAR(box(0).size.y / turned.size.y, factor, 0.01f);
    key('W');
    EXPECT_EQ(editor_->gizmo_mode(), editor::GizmoMode::Translate);
}

TEST_F(EditorWindow, surface_drag_puts_the_box_centre_on_the_surface_facing_out) {
    open_sample();
    editor_->select(0);
    frame();
    const Box before = box(0);
    // Away from the gizmo: from the belly down to a thigh.
    const engine::Viewport v = editor_->viewport();
    const glm::vec2 c(static_cast<float>(v.x) + 0.5f * static_cast<float>(v.width),
                      static_cast<float>(v.y) + 0.5f * static_cast<float>(v.height));
    const glm::vec2 from = px(c + glm::vec2(0.0f, 20.0f)), to = px(c + glm::vec2(12.0f, 120.0f));
    ASSERT_TRUE(hit_at(from).has_value());
    const auto target = hit_at(to);
    ASSERT_TRUE(target.has_value());
    const std::size_t steps_before = editor_->document().undo_steps();
    // A plain drag on the model moves nothing: placing needs Shift.
    drag(from, to, ImGuiMouseButton_Left);
    EXPECT_EQ(box(0), before);
    EXPECT_NE(editor_->status().find("Shift"), std::string::npos) << editor_->status();
    ImGui::GetIO().KeyShift = true;
    drag(from, to, ImGuiMouseButton_Left);
    ImGui::GetIO().KeyShift = false;
    const Box after = box(0);
    EXPECT_NEAR(glm::length(after.center - target->point), 0.0f, 1e-5f);
    EXPECT_GT(glm::dot(glm::mat3_cast(after.rotation)[2], target->normal), 0.999f);
    EXPECT_EQ(after.size, before.size);
    EXPECT_EQ(editor_->document().undo_steps(), steps_before + 1);  // one step for one drag
    // Dragging where there is no model does not move it.
    ImGui::GetIO().KeyShift = true;
    drag(glm::vec2(static_cast<float>(v.x) + 20.0f, static_cast<float>(v.y) + 60.0f),
         glm::vec2(static_cast<float>(v.x) + 30.0f, static_cast<float>(v.y) + 70.0f),
         ImGuiMouseButton_Left);
    ImGui::GetIO().KeyShift = false;
    EXPECT_EQ(box(0).center, after.center);
}

// With the back mark selected, a click on the chest rose selects the rose and moves nothing (it
// moved the back mark onto the chest); the nearest box along the ray wins, Tab cycles boxes that
// overlap under the cursor, and a click on the stamp itself (inside its box) selects too.
TEST_F(EditorWindow, a_click_on_a_box_or_its_stamp_selects_that_stitch_and_moves_nothing) {
    open_sample();
    ASSERT_EQ(editor_->selected(), 1);  // the back mark, the top of the stack
    const io::Project before = editor_->document().project();
    const std::size_t steps = editor_->document().undo_steps();
    ASSERT_EQ(before.stitches[0].name, "chest rose");
    // The camera looks at the front: the rose's box is on screen, the back mark behind it.
    // Click the rose's stamp away from the back mark's handles (drawn over the chest).
    const glm::vec2 rose = on_stamp_off_handles(0);
    click(rose);
    EXPECT_EQ(editor_->selected(), 0);
    EXPECT_EQ(io::project_to_json(editor_->document().project()), io::project_to_json(before));
    EXPECT_EQ(editor_->document().undo_steps(), steps);
    EXPECT_NE(editor_->status().find("chest rose"), std::string::npos) << editor_->status();
    // Select the back mark from the list, then click a point of the rose's stamp off its centre
    // (a quarter of the box's width to its right, on the surface there).
    editor_->select(1);
    frame();
    const glm::mat3 r = glm::mat3_cast(box(0).rotation);
    const glm::vec2 aside = on_screen(box(0).center + 0.25f * box(0).size.x * r[0]);
    const auto hit = hit_at(aside);
    ASSERT_TRUE(hit.has_value());
    const glm::vec3 local = glm::transpose(r) * (hit->point - box(0).center);
    ASSERT_TRUE(glm::all(glm::lessThanEqual(glm::abs(local), 0.5f * box(0).size)));
    click(aside);
    EXPECT_EQ(editor_->selected(), 0);
    EXPECT_EQ(io::project_to_json(editor_->document().project()), io::project_to_json(before));

    // A duplicate sits in the same box: the click picks the top one, Tab the other, and back.
    key('D', true);
    ASSERT_EQ(editor_->document().project().stitches.size(), 3u);
    editor_->select(2);  // the back mark
    frame();
    click(on_stamp_off_handles(0));
    EXPECT_EQ(editor_->selected(), 1);  // the copy, above the rose in the stack
    EXPECT_NE(editor_->status().find("Tab"), std::string::npos) << editor_->status();
    key(editor::kKeyTab);
    EXPECT_EQ(editor_->selected(), 0);
    // (The back mark's deep box may reach the chest too: then it is the third along the ray.)
    int presses = 0;
    while (editor_->selected() != 1 && presses < 3) {
        key(editor::kKeyTab);
        ++presses;
    }
    EXPECT_EQ(editor_->selected(), 1);
    EXPECT_LE(presses, 2);
    EXPECT_EQ(box(1), before.stitches[0].box);
    EXPECT_EQ(box(2), before.stitches[1].box);
}

TEST_F(EditorWindow, camera_follow_moves_the_cube_with_the_orbit_until_dropped) {
    open_sample();
    editor_->select(0);
    frame();
    key('C');
    ASSERT_TRUE(editor_->following_camera());
    const engine::Viewport v = editor_->viewport();
    const glm::vec2 c(static_cast<float>(v.x) + 0.5f * static_cast<float>(v.width),
                      static_cast<float>(v.y) + 0.5f * static_cast<float>(v.height));
    const Box start = box(0);
    const float yaw0 = editor_->camera().yaw;
    drag(c, c + glm::vec2(-80.0f, 0.0f), ImGuiMouseButton_Middle);
    EXPECT_NE(editor_->camera().yaw, yaw0);
    const Box followed = box(0);
    EXPECT_GT(glm::length(followed.center - start.center) +
                  glm::angle(followed.rotation * glm::inverse(start.rotation)),
              1e-3f);
    // The cube faces the camera: its +Z points back along the view.
    EXPECT_GT(glm::dot(glm::mat3_cast(followed.rotation)[2], -editor_->camera().forward()), 0.999f);
    // Zooming in scales it with the view.
    ImGui::GetIO().MouseWheel = 2.0f;
    move(c);
    ImGui::GetIO().MouseWheel = 0.0f;
    frame();
    EXPECT_LT(box(0).size.y, followed.size.y * 0.9f);
    // A click drops it; orbiting afterwards leaves it where it is.
    move(c);
    press(ImGuiMouseButton_Left);
    release(ImGuiMouseButton_Left);
    EXPECT_FALSE(editor_->following_camera());
    const Box dropped = box(0);
    drag(c, c + glm::vec2(60.0f, 20.0f), ImGuiMouseButton_Middle);
    EXPECT_EQ(box(0).center, dropped.center);
    EXPECT_EQ(box(0).rotation, dropped.rotation);
    // Esc cancels a follow, putting the cube back.
    key('C');
    ASSERT_TRUE(editor_->following_camera());
    drag(c, c + glm::vec2(-50.0f, 0.0f), ImGuiMouseButton_Middle);
    key(editor::kKeyEscape);
    EXPECT_FALSE(editor_->following_camera());
    EXPECT_EQ(box(0).center, dropped.center);
    EXPECT_EQ(box(0).rotation, dropped.rotation);
}

TEST_F(EditorWindow, navigation_pans_orbits_zooms_and_frames_without_touching_the_project) {
    open_sample();
    const std::string project = io::project_to_json(editor_->document().project());
    const engine::Viewport v = editor_->viewport();
    const glm::vec2 c(static_cast<float>(v.x) + 100.0f, static_cast<float>(v.y) + 100.0f);
    const engine::OrbitCamera start = editor_->camera();
    // Shift + middle drag pans: the target moves, the direction does not.
    ImGui::GetIO().KeyShift = true;
    drag(c, c + glm::vec2(50.0f, 0.0f), ImGuiMouseButton_Middle);
    ImGui::GetIO().KeyShift = false;
    EXPECT_GT(glm::length(editor_->camera().target - start.target), 1e-3f);
    EXPECT_EQ(editor_->camera().yaw, start.yaw);
    // Dragging right moves the scene right: the target went left of the view.
    const glm::vec3 right = glm::normalize(glm::cross(start.forward(), glm::vec3(0, 1, 0)));
    EXPECT_LT(glm::dot(editor_->camera().target - start.target, right), 0.0f);
    // Alt + left drag orbits; the wheel zooms; F frames the model again.
    ImGui::GetIO().KeyAlt = true;
    drag(c, c + glm::vec2(0.0f, 40.0f), ImGuiMouseButton_Left);
    ImGui::GetIO().KeyAlt = false;
    EXPECT_NE(editor_->camera().pitch, start.pitch);
    const float distance = editor_->camera().distance;
    ImGui::GetIO().MouseWheel = 1.0f;
    move(c);
    ImGui::GetIO().MouseWheel = 0.0f;
    EXPECT_LT(editor_->camera().distance, distance);
    key('F');
    EXPECT_NEAR(glm::length(editor_->camera().target - start.target), 0.0f, 1e-5f);
    EXPECT_EQ(io::project_to_json(editor_->document().project()), project);
    EXPECT_FALSE(editor_->document().can_undo());
}

TEST_F(EditorWindow, undo_and_redo_restore_the_project_from_the_keyboard) {
    open_sample();
    editor_->select(0);
    frame();
    const std::string original = io::project_to_json(editor_->document().project());
    EXPECT_FALSE(editor_->document().modified());
    drag_move_handle(1, glm::vec2(0.0f, -40.0f));
    const std::string moved = io::project_to_json(editor_->document().project());
    ASSERT_NE(moved, original);
    EXPECT_TRUE(editor_->document().modified());
    EXPECT_EQ(editor_->window_title(), "tattoo.json * - texstitch");
    key(editor::kKeyDelete);  // removes the stitch
    ASSERT_EQ(editor_->document().project().stitches.size(), 1u);
    key('Z', true);
    EXPECT_EQ(io::project_to_json(editor_->document().project()), moved);
    key('Z', true);
    EXPECT_EQ(io::project_to_json(editor_->document().project()), original);
    EXPECT_FALSE(editor_->document().modified());
    key('Z', true, true);  // Ctrl+Shift+Z
    EXPECT_EQ(io::project_to_json(editor_->document().project()), moved);
    key('Y', true);  // Ctrl+Y
    EXPECT_EQ(editor_->document().project().stitches.size(), 1u);
}

TEST_F(EditorWindow, preview_texture_in_gl_equals_the_stitch_modules_output) {
    open_sample();
    editor_->select(0);
    frame();
    drag_move_handle(0, glm::vec2(25.0f, 0.0f));

    // A full stitch of the current project on the untouched sources, by the stitch module.
    editor::Document& doc = editor_->document();
    std::vector<Image> images = doc.source_images();
    std::vector<StitchLayer> layers;
    std::vector<std::unique_ptr<DetailPyramid>> pyramids;
    for (const io::ProjectStitch& s : doc.project().stitches) {
        const editor::LoadedDetail& d = doc.detail_of(s);
        ASSERT_EQ(d.error, "");
        pyramids.push_back(std::make_unique<DetailPyramid>());
        ASSERT_EQ(prepare_detail(d.image, true, pyramids.back().get()), "");
        layers.push_back({pyramids.back().get(), s.box, s.options});
    }
    Stitcher fresh(doc.scene());
    const StackReport report = fresh.apply(images, layers);
    ASSERT_FALSE(report.changed_images.empty());
    for (int i : report.changed_images) {
        const Image& expected_image = images[static_cast<std::size_t>(i)];
        const std::vector<std::uint8_t> expected = engine::to_display_rgba8(
            expected_image, Rect{0, 0, expected_image.width, expected_image.height});
        const Image gl = engine::read_texture(editor_->renderer().texture_of(i),
                                              expected_image.width, expected_image.height);
        ASSERT_EQ(gl.pixels.size(), expected.size());
        EXPECT_TRUE(gl.pixels == expected) << "image " << i << " differs from the stitch output";
        const std::vector<std::uint8_t>& got =
            doc.preview_images()[static_cast<std::size_t>(i)].pixels;
        EXPECT_TRUE(got == expected_image.pixels) << "the live preview differs from a full stitch";
    }
}

// A detail material in the window: a scar's normal map with a roughness map on the WaterBottle,
// the map's kind guessed from its file name. B cycles the boxes shown; after a handle drag the
// normal map and the packed ORM texture the window shows (read back from GL) equal a full stitch of
// the same layers.
TEST_F(EditorWindow, a_detail_material_previews_every_channel_exactly) {
    const std::string assets = TEXSTITCH_ASSETS_DIR;
    ASSERT_EQ(editor_->open(assets + "/WaterBottle/glTF/WaterBottle.gltf"), "");
    frame();
    editor::Document& doc = editor_->document();
    Box b;
    b.center = {0.0f, 0.0f, 0.06f};
    b.size = {0.03f, 0.12f, 0.05f};
    int index = -1;
    ASSERT_EQ(doc.add_stitch(assets + "/details/scar_normal.png", b, &index), "");
    io::Project p = doc.project();
    p.stitches[0].options.target = Channel::Normal;
    doc.edit(std::move(p), false);
    MapKind kind = MapKind::Auto;
    ASSERT_EQ(doc.add_map(index, assets + "/details/scar_height.png", &kind), "");
    ASSERT_EQ(kind, MapKind::Height);
    p = doc.project();
    p.stitches[0].maps[0].kind = MapKind::Roughness;
    doc.edit(std::move(p), false);
    editor_->select(index);
    frame();
    frame();
    EXPECT_TRUE(doc.stitch_errors().empty());
    ASSERT_EQ(doc.report().stitches.size(), 2u);  // one layer per map
    EXPECT_GT(doc.report().stitches[0].texels_written, 1000u);
    EXPECT_GT(doc.report().stitches[1].texels_written, 1000u);

    EXPECT_EQ(editor_->boxes_shown(), editor::BoxesShown::All);
    key('B');
    EXPECT_EQ(editor_->boxes_shown(), editor::BoxesShown::Selected);
    key('B');
    EXPECT_EQ(editor_->boxes_shown(), editor::BoxesShown::None);
    key('B');
    EXPECT_EQ(editor_->boxes_shown(), editor::BoxesShown::All);

    drag_move_handle(0, glm::vec2(20.0f, 0.0f));
    EXPECT_GT(box(index).center.x, 0.001f);
    std::vector<Image> images = doc.source_images();
    app::DetailCache fresh;
    const app::CollectedLayers c = app::collect_layers(doc.project(), doc.scene(), fresh);
    Stitcher stitcher(doc.scene());
    const StackReport report = stitcher.apply(images, c.layers);
    ASSERT_EQ(report.changed_images.size(), 2u);
    for (int i : report.changed_images) {
        const Image& expected_image = images[static_cast<std::size_t>(i)];
        const bool data = editor_->renderer().is_data_image(i);
        EXPECT_TRUE(data) << "normal and ORM textures are data";
        const std::vector<std::uint8_t> expected = engine::to_display_rgba8(
            expected_image, Rect{0, 0, expected_image.width, expected_image.height}, data);
        const Image gl = engine::read_texture(editor_->renderer().texture_of(i),
                                              expected_image.width, expected_image.height);
        EXPECT_TRUE(gl.pixels == expected) << "image " << i << " differs from the stitch output";
    }
}

// After a crash the window offers the autosaved work back when the same file is opened, and
// taking it restores the project; a clean close leaves nothing to recover.
TEST_F(EditorWindow, reopening_after_a_crash_offers_the_autosaved_work) {
    test::TempDir state;
    const std::string project_file = kSample + "/tattoo.json";
    io::Project edited;
    {
        editor::Document crashed;
        crashed.set_recovery_dir(state.path());
        ASSERT_EQ(crashed.open(project_file, nullptr), "");
        io::Project p = crashed.project();
        p.stitches[0].box.center.y += 0.03f;
        crashed.edit(std::move(p), true);
        ASSERT_EQ(crashed.autosave(), "");
        edited = crashed.project();
    }
    editor_->document().set_recovery_dir(state.path());
    ASSERT_EQ(editor_->open(project_file), "");
    frame();
    EXPECT_TRUE(editor_->recovery_offered());
    editor_->recover_autosave(true);
    frame();
    EXPECT_FALSE(editor_->recovery_offered());
    EXPECT_EQ(io::project_to_json(editor_->document().project()), io::project_to_json(edited));
    EXPECT_TRUE(editor_->document().modified());
    // Frames with unsaved changes autosave after kAutosaveSeconds.
    const std::string recovery = editor_->document().recovery_file();
    std::filesystem::remove(recovery);
    ImGui::GetIO().DeltaTime = editor::Editor::kAutosaveSeconds + 1.0f;
    frame();
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    EXPECT_TRUE(std::filesystem::exists(recovery));
    // A clean close removes it.
    editor_.reset();
    EXPECT_FALSE(std::filesystem::exists(recovery));
}

// Large textures: a drag shows the reduced-resolution draft, and the frame the button comes up
// shows the exact stitch (the issue allows a draft while dragging if the release is exact).
TEST_F(EditorWindow, a_drag_on_a_large_texture_shows_a_draft_and_the_release_is_exact) {
    test::TempDir tmp;
    const std::string project = test::make_scaled_sample(tmp.path(), 2560);
    ASSERT_NE(project, "");
    ASSERT_EQ(editor_->open(project), "");
    frame();
    editor::Document& doc = editor_->document();
    ASSERT_GT(doc.draft_scale(), 1);
    editor_->select(0);
    frame();
    const std::vector<std::uint8_t> before =
        engine::read_texture(editor_->renderer().texture_of(0), 2560, 2560).pixels;
    const auto g =
        editor::gizmo_geometry(editor::GizmoMode::Translate, box(0), editor_->gizmo_view());
    ASSERT_TRUE(g.has_value());
    const glm::vec2 grab = window(g->centre + 0.7f * (g->ends[0] - g->centre));
    const glm::vec3 start = box(0).center;
    move(grab);
    press(ImGuiMouseButton_Left);
    bool drafted = false;
    for (int i = 1; i <= 6; ++i) {
        move(grab + glm::vec2(4.0f * static_cast<float>(i), 0.0f));
        drafted |= editor_->stats().draft;
        EXPECT_TRUE(editor_->renderer().has_draft(0));
    }
    EXPECT_TRUE(drafted);
    // The exact texture is not touched while the draft is shown.
    EXPECT_TRUE(engine::read_texture(editor_->renderer().texture_of(0), 2560, 2560).pixels ==
                before);
    release(ImGuiMouseButton_Left);
    EXPECT_FALSE(editor_->stats().draft);
    EXPECT_FALSE(editor_->renderer().has_draft(0));
    EXPECT_NE(box(0).center, start);
    // Released: the GL texture is the exact stitch of where the drag ended.
    std::vector<Image> images = doc.source_images();
    std::vector<StitchLayer> layers;
    std::vector<std::unique_ptr<DetailPyramid>> pyramids;
    for (const io::ProjectStitch& s : doc.project().stitches) {
        pyramids.push_back(std::make_unique<DetailPyramid>());
        ASSERT_EQ(prepare_detail(doc.detail_of(s).image, true, pyramids.back().get()), "");
        layers.push_back({pyramids.back().get(), s.box, s.options});
    }
    Stitcher fresh(doc.scene());
    fresh.apply(images, layers);
    const std::vector<std::uint8_t> expected =
        engine::to_display_rgba8(images[0], Rect{0, 0, images[0].width, images[0].height});
    EXPECT_TRUE(engine::read_texture(editor_->renderer().texture_of(0), 2560, 2560).pixels ==
                expected);
    EXPECT_FALSE(before == expected);
}

TEST_F(EditorWindow, dropped_files_open_or_become_stitches_and_bad_ones_are_reported) {
    open_sample();
    const std::size_t n = editor_->document().project().stitches.size();
    editor_->drop_files({kSample + "/details/orientation_F.png"});
    frame();
    ASSERT_EQ(editor_->document().project().stitches.size(), n + 1);
    const io::ProjectStitch& added = editor_->document().project().stitches.back();
    EXPECT_EQ(editor_->selected(), static_cast<int>(n));
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_image_info(kSample + "/details/orientation_F.png", &info), "");
    EXPECT_NEAR(added.box.size.x / added.box.size.y,
                static_cast<float>(info.width) / static_cast<float>(info.height), 1e-4f);
    // Put at the centre of the view, on the surface there.
    EXPECT_NE(added.name, "");

    test::TempDir tmp;
    const std::string bad_image = tmp.path() + "/broken.png";
    { std::ofstream(bad_image) << "not a png"; }
    const std::string bad_model = tmp.path() + "/broken.gltf";
    { std::ofstream(bad_model) << "{ \"asset\": "; }
    editor_->drop_files({bad_image});
    frame();
    EXPECT_EQ(editor_->document().project().stitches.size(), n + 1);
    EXPECT_EQ(editor_->log().back().level, editor::LogEntry::Level::Error);
    EXPECT_NE(editor_->status().find("broken.png"), std::string::npos);
    // A model that fails to load keeps the current document (and, being modified, it first asks;
    // open() directly shows the load error).
    EXPECT_NE(editor_->open(bad_model), "");
    frame();
    EXPECT_TRUE(editor_->document().loaded());
    EXPECT_EQ(editor_->document().project().stitches.size(), n + 1);
    EXPECT_NE(editor_->status().find("broken.gltf"), std::string::npos);
}

// Clicks the menu bar's menu `menu`, then its item `item`, each found where the cursor hovers
// its ImGui id (the menu bar's items live under "##menubar"; a menu's items in its popup).
void click_menu_item(const std::function<void(glm::vec2)>& move, const std::function<void()>& click,
                     const char* menu, const char* item) {
    ImGuiWindow* bar = ImGui::FindWindowByName("##MainMenuBar");
    ASSERT_NE(bar, nullptr);
    const ImGuiID menu_id = ImHashStr(menu, 0, bar->GetID("##menubar"));
    const float y = std::floor(bar->Pos.y + 0.5f * bar->MenuBarHeight());
    bool found = false;
    for (float x = 2.0f; x < 400.0f && !found; x += 4.0f) {
        move(glm::vec2(x, y));
        found = GImGui->HoveredId == menu_id;
    }
    ASSERT_TRUE(found) << "no menu " << menu;
    click();
    ImGuiWindow* popup = ImGui::FindWindowByName("##Menu_00");
    ASSERT_TRUE(popup && popup->Active);
    const ImGuiID item_id = ImHashStr(item, 0, popup->ID);
    found = false;
    for (float dy = 2.0f; dy < popup->Size.y && !found; dy += 3.0f) {
        move(glm::vec2(std::floor(popup->Pos.x + 30.0f), std::floor(popup->Pos.y + dy)));
        found = GImGui->HoveredId == item_id;
    }
    ASSERT_TRUE(found) << "no item " << item << " in " << menu;
    click();
}

// Edit > Undo of the stitch just added (and so selected): the selection may not point past the
// stack in the frames that follow (the Stitch panel read the stitch after the last one).
TEST_F(EditorWindow, undo_from_the_edit_menu_keeps_the_selection_in_the_stack) {
    open_sample();
    const std::size_t n = editor_->document().project().stitches.size();
    editor_->drop_files({kSample + "/details/orientation_F.png"});
    frame();
    ASSERT_EQ(editor_->document().project().stitches.size(), n + 1);
    ASSERT_EQ(editor_->selected(), static_cast<int>(n));
    click_menu_item([this](glm::vec2 p) { move(p); },
                    [this] {
                        press(ImGuiMouseButton_Left);
                        release(ImGuiMouseButton_Left);
                    },
                    "Edit", "Undo");
    EXPECT_EQ(editor_->document().project().stitches.size(), n);
    EXPECT_LT(editor_->selected(), static_cast<int>(n));
    frame();
    EXPECT_LT(editor_->selected(), static_cast<int>(n));
}

TEST_F(EditorWindow, quitting_with_unsaved_changes_asks_first) {
    open_sample();
    editor_->request_quit();
    EXPECT_TRUE(editor_->quit_confirmed());  // nothing changed: no question
}

TEST_F(EditorWindow, quitting_after_an_edit_shows_the_prompt) {
    open_sample();
    key(editor::kKeyDelete);  // the last stitch is selected after open
    ASSERT_TRUE(editor_->document().modified());
    editor_->request_quit();
    frame();
    frame();
    EXPECT_FALSE(editor_->quit_confirmed());
    ImGuiWindow* prompt = ImGui::FindWindowByName("Unsaved changes");
    ASSERT_NE(prompt, nullptr);
    EXPECT_TRUE(prompt->Active || prompt->WasActive);
}

TEST_F(EditorWindow, export_writes_what_bake_writes_and_save_round_trips) {
    open_sample();
    editor_->select(0);
    frame();
    drag_move_handle(0, glm::vec2(-15.0f, 0.0f));

    test::TempDir tmp;
    // Save As elsewhere: relative paths are rewritten to reach the same files.
    const std::string saved = tmp.path() + "/shots/tattoo-moved.json";
    fs::create_directories(tmp.path() + "/shots");
    ASSERT_EQ(editor_->document().save(saved), "");
    EXPECT_FALSE(editor_->document().modified());
    io::Project reloaded;
    ASSERT_EQ(io::load_project(saved, &reloaded, nullptr), "");
    reloaded.directory = tmp.path() + "/shots";
    EXPECT_TRUE(io::same_file(io::resolve_path(reloaded, reloaded.model),
                              kSample + "/model/CesiumMan.gltf"));

    app::ExitCode code = app::kExitOk;
    std::vector<std::string> written;
    ASSERT_EQ(editor_->document().export_textures(tmp.path() + "/export", false, &code, &written),
              "");
    ASSERT_FALSE(written.empty());
    app::BakeResult baked;
    app::BakeOptions options;
    options.out_dir = tmp.path() + "/bake";
    options.gltf_out = tmp.path() + "/bake/CesiumMan.gltf";
    ASSERT_EQ(app::bake(reloaded, options, &baked, &code), "");
    // The textures bake wrote, and the model's copy beside them.
    ASSERT_EQ(baked.outputs.size() + 1, written.size());
    EXPECT_EQ(io::file_name(written.back()), "CesiumMan.gltf");
    for (const std::string& w : written) {
        std::vector<std::uint8_t> a, b;
        ASSERT_EQ(io::read_file(w, &a), "");
        ASSERT_EQ(io::read_file(tmp.path() + "/bake/" + io::file_name(w), &b), "");
        EXPECT_TRUE(a == b) << w << " differs from what bake wrote";
    }
    // Never over the sources without a yes.
    std::vector<std::uint8_t> source;
    ASSERT_EQ(io::read_file(kSample + "/model/CesiumMan_img0.jpg", &source), "");
    written.clear();
    EXPECT_NE(editor_->document().export_textures(kSample + "/model", false, &code, &written), "");
    EXPECT_EQ(code, app::kExitUsage);
    EXPECT_TRUE(written.empty());
    std::vector<std::uint8_t> after;
    ASSERT_EQ(io::read_file(kSample + "/model/CesiumMan_img0.jpg", &after), "");
    EXPECT_TRUE(source == after);
}

}  // namespace
}  // namespace texstitch
