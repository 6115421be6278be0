// The command line's parsers (app/src/cli_args.cpp) without a process: which field each option
// fills, and which usage error each incomplete command gets.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_args.h"
#include "cli_batch.h"
#include "support/temp_dir.h"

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
    // An empty argument names no project, before or after one: the bake stays a single one.
    BakeArgs b;
    EXPECT_EQ(app::parse_bake_args({"", "shot.json", "-o", "out"}, &b), "");
    EXPECT_EQ(b.projects, Args{"shot.json"});
    EXPECT_FALSE(b.is_batch());
    BakeArgs c;
    EXPECT_EQ(app::parse_bake_args({"shot.json", "", "-o", "out"}, &c), "");
    EXPECT_EQ(c.projects, Args{"shot.json"});
    EXPECT_FALSE(c.is_batch());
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
    EXPECT_EQ(error({"a.json", "b.json", "-o", "out"}), "");  // a batch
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

TEST(cli_args, several_projects_or_a_list_make_a_batch_with_its_options) {
    BakeArgs a;
    ASSERT_EQ(app::parse_bake_args({"a.json", "b.json", "-o", "root", "--jobs", "3",
                                    "--memory-budget", "512M", "--fail-fast", "--force"},
                                   &a),
              "");
    EXPECT_TRUE(a.is_batch());
    EXPECT_EQ(a.projects, (Args{"a.json", "b.json"}));
    EXPECT_EQ(a.batch.jobs, 3);
    EXPECT_EQ(a.batch.memory_budget, 512ull * 1024 * 1024);
    EXPECT_TRUE(a.batch.fail_fast && a.batch.force);
    BakeArgs l;
    ASSERT_EQ(app::parse_bake_args({"--list", "all.txt", "-o", "root", "--slice", "0/4", "-j", "2",
                                    "--memory-budget", "1.5G"},
                                   &l),
              "");
    EXPECT_TRUE(l.is_batch());  // a list makes a batch even if it holds one project
    EXPECT_EQ(l.batch.list, "all.txt");
    EXPECT_EQ(l.batch.slice_index, 0);
    EXPECT_EQ(l.batch.slice_count, 4);
    EXPECT_EQ(l.batch.jobs, 2);
    EXPECT_EQ(l.batch.memory_budget, 3ull * 512 * 1024 * 1024);
    BakeArgs r;
    ASSERT_EQ(app::parse_bake_args({"--list", "all.txt", "-o", "root", "--range", "3-7"}, &r), "");
    EXPECT_EQ(r.batch.range_first, 3);
    EXPECT_EQ(r.batch.range_last, 7);
}

TEST(cli_args, batch_usage_errors) {
    const auto error = [](Args args) {
        BakeArgs a;
        return app::parse_bake_args(args, &a);
    };
    EXPECT_EQ(error({"a.json", "-o", "o", "--jobs", "2"}),
              "--jobs is for a batch: give several projects or --list");
    EXPECT_EQ(error({"a.json", "-o", "o", "--force"}),
              "--force is for a batch: give several projects or --list");
    EXPECT_EQ(error({"a.json", "b.json", "-o", "o", "--gltf", "x.gltf"}),
              "--gltf names one model copy; it cannot be used with several projects");
    EXPECT_EQ(error({"a.json", "b.json", "-o", "o", "--model", "m.glb"}),
              "give either project files or --model/--detail, not both");
    EXPECT_EQ(error({"--list", "l", "-o", "o", "--slice", "1/2", "--range", "1-2"}),
              "give either --slice or --range, not both");
    EXPECT_EQ(error({"--slice", "4/4"}), "--slice must be I/N with 0 <= I < N, e.g. 3/8");
    EXPECT_EQ(error({"--slice", "-1/4"}), "--slice must be I/N with 0 <= I < N, e.g. 3/8");
    EXPECT_EQ(error({"--slice", "1"}), "--slice must be I/N with 0 <= I < N, e.g. 3/8");
    EXPECT_EQ(error({"--range", "5-4"}),
              "--range must be FIRST-LAST with 1 <= FIRST <= LAST, e.g. 1-20");
    EXPECT_EQ(error({"--range", "0-4"}),
              "--range must be FIRST-LAST with 1 <= FIRST <= LAST, e.g. 1-20");
    EXPECT_EQ(error({"--jobs", "0"}), "--jobs needs a positive number");
    EXPECT_EQ(error({"--memory-budget", "12Q"}), "--memory-budget needs a size, e.g. 8G or 512M");
    EXPECT_EQ(error({"--memory-budget", "-1G"}), "--memory-budget needs a size, e.g. 8G or 512M");
    EXPECT_EQ(error({"--list", ""}), "--list needs a file of project paths");
}

// Slices of one list, for every slice count from 1 to 30 over lists of 0 to 40 projects: each
// position in exactly one slice, the slices in order and contiguous, sizes differing by at most
// one (larger ones first).
TEST(cli_args, slices_partition_the_list_in_order) {
    for (std::size_t n = 0; n <= 40; ++n) {
        for (int k = 1; k <= 30; ++k) {
            std::vector<std::size_t> all;
            std::size_t prev = n + 1;
            for (int i = 0; i < k; ++i) {
                app::BatchArgs b;
                b.slice_index = i;
                b.slice_count = k;
                const std::vector<std::size_t> part = app::select_projects(n, b);
                // n = q k + r: the first r slices take q + 1.
                const std::size_t q = n / static_cast<std::size_t>(k),
                                  r = n % static_cast<std::size_t>(k);
                EXPECT_EQ(part.size(), q + (static_cast<std::size_t>(i) < r ? 1 : 0));
                EXPECT_LE(part.size(), prev);
                prev = part.size();
                all.insert(all.end(), part.begin(), part.end());
            }
            ASSERT_EQ(all.size(), n) << n << " in " << k;
            for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(all[i], i);
        }
    }
    // 23 in 5 by hand: 5, 5, 5, 4, 4.
    app::BatchArgs b;
    b.slice_index = 3;
    b.slice_count = 5;
    EXPECT_EQ(app::select_projects(23, b), (std::vector<std::size_t>{15, 16, 17, 18}));
    app::BatchArgs r;
    r.range_first = 3;
    r.range_last = 5;
    EXPECT_EQ(app::select_projects(10, r), (std::vector<std::size_t>{2, 3, 4}));
    r.range_last = 99;  // clipped to the list
    EXPECT_EQ(app::select_projects(4, r), (std::vector<std::size_t>{2, 3}));
    r.range_first = 7;
    EXPECT_TRUE(app::select_projects(4, r).empty());
    EXPECT_EQ(app::select_projects(3, app::BatchArgs{}), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(cli_args, two_projects_with_one_stem_are_refused) {
    EXPECT_EQ(app::check_stems({"a/hero.json", "b/villain.json", "c/crowd.json"}), "");
    const std::string e = app::check_stems({"a/hero.json", "b/villain.json", "c/hero.json"});
    EXPECT_NE(e.find("'hero'"), std::string::npos) << e;
    EXPECT_NE(e.find("a/hero.json and c/hero.json"), std::string::npos) << e;
    EXPECT_NE(app::check_stems({"hero.json", "hero.project"}), "");
}

TEST(cli_args, a_list_file_skips_blanks_and_comments_and_resolves_from_its_folder) {
    test::TempDir t;
    std::filesystem::create_directories(t.file("lists"));
    t.write("lists/all.txt", std::string("# the logo change\n  hero.json  \n\n"
                                         "sub/villain.json\r\n/abs/crowd.json\n   # done\n"));
    std::vector<std::string> got;
    ASSERT_EQ(app::read_project_list(t.file("lists/all.txt"), &got), "");
    EXPECT_EQ(got, (Args{t.file("lists/hero.json"), t.file("lists/sub/villain.json"),
                         "/abs/crowd.json"}));
    std::vector<std::string> none;
    const std::string e = app::read_project_list(t.file("absent.txt"), &none);
    EXPECT_NE(e.find("absent.txt"), std::string::npos) << e;
}

TEST(cli_args, the_progress_line_shows_done_total_elapsed_and_time_left) {
    // 7 of 20 in 3 s: 10 of 30 cells; 13 more at 3/7 s each is 5.6 s, shown as 0:06.
    EXPECT_EQ(app::progress_line(7, 20, 3.0, 30),
              "[##########....................] 7/20 projects  elapsed 0:03  left 0:06");
    EXPECT_EQ(app::progress_line(0, 4, 0.2, 8), "[........] 0/4 projects  elapsed 0:00  left --:--");
    EXPECT_EQ(app::progress_line(4, 4, 125.0, 8), "[########] 4/4 projects  elapsed 2:05  left 0:00");
    // 1 of 2 after an hour: another hour left.
    EXPECT_EQ(app::progress_line(1, 2, 3725.0, 4), "[##..] 1/2 projects  elapsed 1:02:05  left 1:02:05");
}

}  // namespace
}  // namespace texstitch
