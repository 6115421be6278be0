// The editor's GL-free logic: picking, surface drag, camera-follow and undo.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "editor/history.h"
#include "editor/placement.h"
#include "support/scenes.h"

namespace texstitch {
namespace {

glm::vec3 axis(const Box& b, int i) {
    return glm::mat3_cast(b.rotation)[i];
}

engine::OrbitCamera camera_at(float yaw, float pitch, float distance) {
    engine::OrbitCamera c;
    c.yaw = yaw;
    c.pitch = pitch;
    c.distance = distance;
    c.aspect = 4.0f / 3.0f;
    return c;
}

TEST(editor_pick, ray_through_the_centre_pixel_looks_along_the_view) {
    const engine::OrbitCamera c = camera_at(0.4f, 0.2f, 3.0f);
    const editor::Ray r = editor::ray_through_pixel(c, 160.0f, 120.0f, 320, 240);
    EXPECT_NEAR(glm::dot(r.direction, c.forward()), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(r.origin - c.eye()), 0.0f, 1e-5f);
}

TEST(editor_pick, the_nearest_surface_wins_and_its_normal_faces_the_viewer) {
    // Two quads: one at z = 0, one at z = 0.3 covering only x < 0.
    Primitive back = test::unit_quad(0.0f);
    Primitive front = test::unit_quad(0.3f);
    for (glm::vec3& p : front.positions) p.x = p.x * 0.5f - 0.25f;
    const Scene scene = test::scene_of({back, front}, 8, 8);
    const editor::Ray left{{-0.2f, 0.1f, 5.0f}, {0.0f, 0.0f, -1.0f}};
    auto hit = editor::pick_surface(scene, left);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->point.z, 0.3f, 1e-5f);
    EXPECT_EQ(hit->primitive, 1u);
    const editor::Ray right{{0.3f, 0.1f, 5.0f}, {0.0f, 0.0f, -1.0f}};
    hit = editor::pick_surface(scene, right);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->point.z, 0.0f, 1e-5f);
    EXPECT_NEAR(hit->normal.z, 1.0f, 1e-5f);
    // From behind, the normal turns to the viewer.
    hit = editor::pick_surface(scene, editor::Ray{{0.3f, 0.1f, -5.0f}, {0.0f, 0.0f, 1.0f}});
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->normal.z, -1.0f, 1e-5f);
    EXPECT_FALSE(editor::pick_surface(scene, editor::Ray{{3.0f, 0.0f, 5.0f}, {0.0f, 0.0f, -1.0f}})
                     .has_value());
}

TEST(editor_pick, a_ray_enters_an_oriented_box_where_the_slabs_say) {
    // A box 2 x 1 x 1 at (0, 0, -5), turned 90 degrees about Y: its 2-unit X runs along Z.
    Box b;
    b.center = {0.0f, 0.0f, -5.0f};
    b.size = {2.0f, 1.0f, 1.0f};
    b.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    const editor::Ray down_z{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}};
    const auto t = editor::ray_box(down_z, b);
    ASSERT_TRUE(t.has_value());
    EXPECT_NEAR(*t, 4.0f, 1e-5f);  // the near face at z = -5 + 1
    // 0.6 to the side: outside the half-width of 0.5 across the ray.
    EXPECT_FALSE(editor::ray_box({{0.6f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}}, b).has_value());
    EXPECT_TRUE(editor::ray_box({{0.4f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}}, b).has_value());
    // Behind the origin: no hit; from inside: 0.
    EXPECT_FALSE(editor::ray_box({{0.0f, 0.0f, -7.0f}, {0.0f, 0.0f, -1.0f}}, b).has_value());
    const auto inside = editor::ray_box({{0.0f, 0.0f, -5.5f}, {0.0f, 0.0f, -1.0f}}, b);
    ASSERT_TRUE(inside.has_value());
    EXPECT_EQ(*inside, 0.0f);
}

TEST(editor_pick, the_nearest_box_along_the_ray_comes_first_and_the_surface_hides_boxes_behind) {
    auto cube = [](float z, float side) {
        Box b;
        b.center = {0.0f, 0.0f, z};
        b.size = glm::vec3(side);
        return b;
    };
    const editor::Ray ray{{0.0f, 0.0f, 10.0f}, {0.0f, 0.0f, -1.0f}};
    // Entries at 10 - (z + side / 2): 7.5, 9.5 (hidden: none), 5.5.
    std::vector<std::optional<Box>> boxes = {cube(2.0f, 1.0f), std::nullopt, cube(0.0f, 1.0f),
                                             cube(4.0f, 1.0f)};
    EXPECT_EQ(editor::boxes_along_ray(ray, boxes, std::nullopt), (std::vector<int>{3, 0, 2}));
    // A surface at distance 8 (z = 2) hides the box entered at 9.5, not the one around z = 2.
    EXPECT_EQ(editor::boxes_along_ray(ray, boxes, 8.0f), (std::vector<int>{3, 0}));
    // Two equal boxes: the later (higher in the stack) first.
    boxes = {cube(0.0f, 1.0f), cube(0.0f, 1.0f)};
    EXPECT_EQ(editor::boxes_along_ray(ray, boxes, std::nullopt), (std::vector<int>{1, 0}));
    // A ray beside them all meets none.
    EXPECT_TRUE(
        editor::boxes_along_ray({{3.0f, 0.0f, 10.0f}, {0.0f, 0.0f, -1.0f}}, boxes, std::nullopt)
            .empty());
}

TEST(editor_surface_drag, the_box_sits_on_the_surface_facing_its_normal_with_size_and_roll_kept) {
    const Scene scene = test::scene_of({test::cylinder(0.5f, 2.0f, 64)}, 8, 8);
    Box box = test::box_at({0, 0, 2}, {0.3f, 0.2f, 0.4f},
                           glm::angleAxis(glm::radians(25.0f), glm::vec3(0, 0, 1)));
    // Drag onto the cylinder's +X side.
    const auto hit =
        editor::pick_surface(scene, editor::Ray{{3.0f, 0.1f, 0.0f}, {-1.0f, 0.0f, 0.0f}});
    ASSERT_TRUE(hit.has_value());
    const Box placed = editor::place_on_surface(box, *hit);
    EXPECT_NEAR(glm::length(placed.center - hit->point), 0.0f, 1e-6f);
    EXPECT_NEAR(placed.center.x, 0.5f, 0.01f);
    EXPECT_NEAR(glm::dot(axis(placed, 2), hit->normal), 1.0f, 1e-5f) << "faces along the normal";
    EXPECT_EQ(placed.size, box.size);
    // Dragging along a flat surface facing +Z keeps the 25 degree roll exactly.
    const Scene quad = test::scene_of({test::unit_quad()}, 8, 8);
    const auto flat =
        editor::pick_surface(quad, editor::Ray{{0.2f, 0.1f, 2.0f}, {0.0f, 0.0f, -1.0f}});
    ASSERT_TRUE(flat.has_value());
    const Box slid = editor::place_on_surface(box, *flat);
    EXPECT_NEAR(std::fabs(glm::dot(slid.rotation, box.rotation)), 1.0f, 1e-5f);
    EXPECT_NEAR(slid.center.x, 0.2f, 1e-5f);
}

TEST(editor_camera_follow, the_cube_faces_the_camera_and_turns_and_scales_with_it) {
    Box box = test::box_at({0, 0, 0}, {0.4f, 0.2f, 0.3f});
    engine::OrbitCamera c = camera_at(0.0f, 0.0f, 4.0f);
    c.target = {0.1f, 0.5f, 0.0f};
    Box followed = editor::follow_camera(box, c, 0.5f);
    EXPECT_NEAR(glm::length(followed.center - c.target), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(axis(followed, 2), glm::normalize(c.eye() - c.target)), 1.0f, 1e-5f);
    EXPECT_NEAR(followed.size.x / followed.size.y, 2.0f, 1e-5f) << "aspect kept";
    EXPECT_NEAR(followed.size.z / followed.size.x, 0.75f, 1e-5f) << "depth ratio kept";
    // Orbiting turns the cube with the view; zooming out scales it.
    c.orbit(glm::radians(90.0f), 0.0f);
    Box turned = editor::follow_camera(box, c, 0.5f);
    EXPECT_NEAR(glm::dot(axis(turned, 2), glm::normalize(c.eye() - c.target)), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(axis(turned, 2), axis(followed, 2)), 0.0f, 1e-5f);
    c.zoom(2.0f);
    EXPECT_NEAR(editor::follow_camera(box, c, 0.5f).size.y, 2.0f * turned.size.y, 1e-5f);
}

TEST(editor_history, undo_redo_amend_and_the_step_limit) {
    editor::History<std::string> h("a", 3);
    EXPECT_FALSE(h.can_undo());
    h.push("b");
    h.push("c");
    h.amend("c2");  // a drag updating its own step
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(h.current(), "b");
    EXPECT_TRUE(h.redo());
    EXPECT_EQ(h.current(), "c2");
    EXPECT_TRUE(h.undo());
    h.push("d");  // a new edit drops the redo branch
    EXPECT_FALSE(h.can_redo());
    h.push("e");
    h.push("f");
    EXPECT_EQ(h.undo_steps(), 3u) << "oldest steps fall off";
    while (h.undo()) {
    }
    EXPECT_EQ(h.current(), "b");
}

}  // namespace
}  // namespace texstitch
