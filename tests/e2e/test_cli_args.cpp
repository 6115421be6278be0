// The command line's parsers (app/src/cli_args.cpp) without a process: which field each option
// fills, and which usage error each incomplete command gets.
#include <gtest/gtest.h>

#include "cli_args.h"

namespace texstitch {
namespace {

using app::BakeArgs;
using Args = std::vector<std::string>;

TEST(cli_args, every_bake_option_lands_in_its_field) {
    BakeArgs a;
    ASSERT_EQ(app::parse_bake_args({"--model",
                                    "m.glb",
                                    "--detail",
                                    "d.png",
                                    "--name",
                                    "scar",
                                    "--center",
                                    "1,2,3",
                                    "--size",
                                    "4,5,6",
                                    "--rotation",
                                    "0,0.6,0,0.8",
                                    "--target",
                                    "normal",
                                    "--kind",
                                    "height",
                                    "--strength",
                                    "2.5",
                                    "--normal-convention",
                                    "directx",
                                    "--map",
                                    "roughness=r.png",
                                    "--mask",
                                    "k.png",
                                    "--no-facing",
                                    "--no-occlusion",
                                    "--opacity",
                                    "0.25",
                                    "--blend",
                                    "multiply",
                                    "--angle-fade",
                                    "40,80",
                                    "--depth-fade",
                                    "0.5",
                                    "--padding",
                                    "fill",
                                    "--projection",
                                    "wrap",
                                    "--threads",
                                    "3",
                                    "--gltf",
                                    "copy.glb",
                                    "--allow-source-dir",
                                    "--json",
                                    "--out",
                                    "outdir"},
                                   &a),
              "");
    EXPECT_FALSE(a.help);
    EXPECT_TRUE(a.projects.empty());
    EXPECT_TRUE(a.single_form);
    EXPECT_EQ(a.out_dir, "outdir");
    EXPECT_TRUE(a.json);
    EXPECT_EQ(a.options.gltf_out, "copy.glb");
    EXPECT_TRUE(a.options.allow_source_dir);
    EXPECT_EQ(a.options.threads, 3);
    EXPECT_EQ(a.options.out_dir, "");
    const app::SingleStitchArgs& s = a.single;
    EXPECT_EQ(s.model, "m.glb");
    EXPECT_EQ(s.detail, "d.png");
    EXPECT_EQ(s.name, "scar");
    EXPECT_TRUE(s.has_center && s.has_size);
    EXPECT_EQ(s.stitch.box.center, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.stitch.box.size, glm::vec3(4, 5, 6));
    // qx,qy,qz,qw on the command line; glm::quat takes w first.
    EXPECT_EQ(s.stitch.box.rotation, glm::quat(0.8f, 0.0f, 0.6f, 0.0f));
    const StitchOptions& o = s.stitch.options;
    EXPECT_EQ(o.target, Channel::Normal);
    EXPECT_EQ(o.source, MapKind::Height);
    EXPECT_EQ(o.bump_strength, 2.5f);
    EXPECT_TRUE(o.normal_directx);
    EXPECT_FALSE(o.facing);
    EXPECT_FALSE(o.occlusion);
    EXPECT_EQ(o.opacity, 0.25f);
    EXPECT_EQ(o.blend, BlendMode::Multiply);
    EXPECT_EQ(o.angle_fade_start, 40.0f);
    EXPECT_EQ(o.angle_fade_end, 80.0f);
    EXPECT_EQ(o.depth_fade, 0.5f);
    EXPECT_EQ(o.padding, kPaddingFill);
    EXPECT_EQ(o.projection, Projection::Wrap);
    ASSERT_EQ(s.stitch.maps.size(), 1u);
    EXPECT_EQ(s.stitch.maps[0].kind, MapKind::Roughness);
    EXPECT_EQ(s.stitch.maps[0].image, "r.png");
    EXPECT_EQ(s.stitch.mask, "k.png");
}

TEST(cli_args, a_project_bake_and_its_defaults) {
    BakeArgs a;
    ASSERT_EQ(app::parse_bake_args({"shot.json", "-o", "out", "--padding", "7"}, &a), "");
    EXPECT_EQ(a.projects, Args{"shot.json"});
    EXPECT_FALSE(a.single_form);
    EXPECT_FALSE(a.json);
    EXPECT_EQ(a.options.threads, 0);
    EXPECT_EQ(a.single.name, "stitch");
    EXPECT_EQ(a.single.stitch.options.padding, 7);
    // An empty argument names no project; after one, it is a second.
    BakeArgs b;
    EXPECT_EQ(app::parse_bake_args({"", "shot.json", "-o", "out"}, &b), "");
    EXPECT_EQ(b.projects, Args{"shot.json"});
    BakeArgs c;
    EXPECT_EQ(app::parse_bake_args({"shot.json", "", "-o", "out"}, &c),
              "more than one project given (shot.json, )");
}

TEST(cli_args, bake_usage_errors_come_in_the_order_the_parser_meets_them) {
    const Args single = {"--model", "m.glb",  "--detail", "d.png", "--center",
                         "0,0,0",   "--size", "1,1,1",    "-o",    "out"};
    const auto error = [](Args args) {
        BakeArgs a;
        return app::parse_bake_args(args, &a);
    };
    EXPECT_EQ(error(single), "");
    EXPECT_EQ(error({}), "no output folder: add -o OUT_DIR");
    EXPECT_EQ(error({"-o", "out"}), "no project file given");
    EXPECT_EQ(error({"a.json", "b.json", "-o", "out"}),
              "more than one project given (a.json, b.json)");
    EXPECT_EQ(error({"--frobnicate", "--threads", "x"}), "unknown option --frobnicate");
    EXPECT_EQ(error({"--threads", "0", "--frobnicate"}), "--threads needs a positive number");
    EXPECT_EQ(error({"-o"}), "-o needs a folder");
    EXPECT_EQ(error({"--map", "auto=x.png"}), "--map must be KIND=IMAGE, e.g. normal=scar_n.png");
    EXPECT_EQ(error({"--mask", ""}), "--mask needs an image file");
    EXPECT_EQ(error({"--projection", "cylinder"}), "--projection must be box or wrap");
    Args with = single;
    with.push_back("p.json");
    EXPECT_EQ(error(with), "give either a project file or --model/--detail, not both");
    EXPECT_EQ(error({"--detail", "d.png", "-o", "out"}), "--model is missing");
    EXPECT_EQ(error({"--model", "m.glb", "-o", "out"}), "--detail is missing");
    EXPECT_EQ(error({"--model", "m", "--detail", "d", "--size", "1,1,1", "-o", "o"}),
              "--center is missing");
    EXPECT_EQ(error({"--model", "m", "--detail", "d", "--center", "1,1,1", "-o", "o"}),
              "--size is missing");
    with = single;
    with.insert(with.end(), {"--size", "1,0,1"});
    EXPECT_NE(error(with).find("'size'"), std::string::npos) << error(with);
}

TEST(cli_args, help_stops_the_parse_where_it_stands) {
    BakeArgs a;
    EXPECT_EQ(app::parse_bake_args({"--help", "--threads", "0"}, &a), "");
    EXPECT_TRUE(a.help);
    BakeArgs b;
    EXPECT_EQ(app::parse_bake_args({"--threads", "0", "-h"}, &b),
              "--threads needs a positive number");
    app::InfoArgs i;
    EXPECT_EQ(app::parse_info_args({"--json", "--help", "--frobnicate"}, &i), "");
    EXPECT_TRUE(i.help && i.json);
}

TEST(cli_args, info_takes_the_last_model_and_json) {
    app::InfoArgs a;
    EXPECT_EQ(app::parse_info_args({"a.glb", "--json", "b.gltf"}, &a), "");
    EXPECT_EQ(a.model, "b.gltf");
    EXPECT_TRUE(a.json);
    app::InfoArgs b;
    EXPECT_EQ(app::parse_info_args({"a.glb", ""}, &b), "no model given");
    EXPECT_EQ(app::parse_info_args({"--x"}, &b), "unknown option --x");
}

}  // namespace
}  // namespace texstitch
