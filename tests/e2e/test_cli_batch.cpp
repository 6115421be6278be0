// `texstitch bake A.json B.json ... -o OUT_ROOT`, as a pipeline script drives it: every project's
// textures in OUT_ROOT/<stem>/ and byte for byte what a bake of that project alone writes; a
// failed project named once and never stopping the others; up-to-date projects skipped; and the
// single bake's promises (one-line errors, sources untouched, atomic writes) kept in a batch.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/cli_run.h"
#include "support/temp_dir.h"
#include "texstitch/io/files.h"

namespace fs = std::filesystem;

namespace texstitch {
namespace {

using Result = test::CliResult;



std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    std::string line;
    while (std::getline(in, line)) out.push_back(line);
    return out;
}

int count_lines_with(const std::string& text, const std::string& needle) {
    int n = 0;
    for (const std::string& l : lines_of(text)) n += l.find(needle) != std::string::npos;
    return n;
}

std::vector<std::uint8_t> bytes_of(const std::string& path) {
    std::vector<std::uint8_t> b;
    EXPECT_EQ(io::read_file(path, &b), "");
    return b;
}

// Every file under `dir` (relative path -> bytes), hidden ones included.
std::map<std::string, std::vector<std::uint8_t>> tree(const std::string& dir) {
    std::map<std::string, std::vector<std::uint8_t>> out;
    if (!fs::exists(dir)) return out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.is_regular_file())
            out[fs::relative(e.path(), dir).string()] = bytes_of(e.path().string());
    }
    return out;
}

// A project of one stitch on a shared model, written at `t/name`.
std::string project(const test::TempDir& t, const std::string& name, const std::string& model,
                    const std::string& detail, const std::string& center,
                    const std::string& size) {
    t.write(name, std::string(R"({"version": 1, "model": ")") + test::asset(model) +
                      R"(", "stitches": [{"name": "s", "detail": ")" + test::asset(detail) +
                      R"(", "center": [)" + center + R"(], "rotation": [0, 0, 0, 1], "size": [)" +
                      size + "]}]}");
    return t.file(name);
}

std::string duck(const test::TempDir& t, const std::string& name, const std::string& center) {
    return project(t, name, "Duck/Duck.glb", "details/orientation_F.png", center, "0.5,0.5,0.8");
}

std::string box(const test::TempDir& t, const std::string& name) {
    return project(t, name, "BoxTextured/BoxTextured.gltf", "details/tattoo_rose.png", "0,0,0.5",
                   "1,1,0.2");
}

// The files of an output folder under their final names: no hidden file (the bake record, or a
// temporary file a killed write left).
std::map<std::string, std::vector<std::uint8_t>> textures(const std::string& dir) {
    auto all = tree(dir);
    for (auto it = all.begin(); it != all.end();)
        it = it->first[0] == '.' ? all.erase(it) : std::next(it);
    return all;
}

TEST(cli_batch, each_project_lands_in_its_stem_folder_exactly_as_a_bake_of_it_alone) {
    test::TempDir t;
    const std::string a = duck(t, "duck_head.json", "0.1,0.9,0.5");
    const std::string b = duck(t, "duck_side.json", "0.6,0.6,0.0");
    const std::string c = box(t, "box_front.json");
    const std::vector<std::string> sources = {test::asset("Duck/Duck.glb"),
                                              test::asset("BoxTextured/CesiumLogoFlat.png"),
                                              test::asset("details/orientation_F.png")};
    std::vector<std::vector<std::uint8_t>> before;
    for (const std::string& s : sources) before.push_back(bytes_of(s));
    const Result r = test::run_cli("bake " + test::shell_quote(a) + " " + test::shell_quote(b) + " " + test::shell_quote(c) + " --jobs 2 -o " +
                             test::shell_quote(t.file("root")),
                         t);
    ASSERT_EQ(r.code, 0) << r.err;
    for (const std::string& p : {a, b, c}) {
        const std::string stem = fs::path(p).stem().string();
        SCOPED_TRACE(stem);
        const Result alone = test::run_cli("bake " + test::shell_quote(p) + " -o " + test::shell_quote(t.file("alone/" + stem)), t);
        ASSERT_EQ(alone.code, 0) << alone.err;
        const auto want = tree(t.file("alone/" + stem));
        ASSERT_FALSE(want.empty());
        EXPECT_EQ(textures(t.file("root/" + stem)), want);
        // Nothing else: no temporary file, only the bake's record beside the textures.
        EXPECT_EQ(tree(t.file("root/" + stem)).size(), want.size() + 1);
        EXPECT_EQ(count_lines_with(r.err, "baked " + p + ": 1 texture in "), 1) << r.err;
    }
    EXPECT_EQ(tree(t.file("root")).size(), 6u);
    EXPECT_NE(r.err.find("batch: 3 baked, 0 skipped (up to date), 0 failed"), std::string::npos)
        << r.err;
    for (std::size_t i = 0; i < sources.size(); ++i)
        EXPECT_EQ(bytes_of(sources[i]), before[i]) << sources[i] << " changed";
}

TEST(cli_batch, two_projects_with_one_stem_are_an_error_before_anything_is_written) {
    test::TempDir t;
    fs::create_directories(t.file("a"));
    fs::create_directories(t.file("b"));
    const std::string one = duck(t, "a/hero.json", "0.1,0.9,0.5");
    const std::string two = duck(t, "b/hero.json", "0.1,0.9,0.5");
    const std::string other = box(t, "box.json");
    const Result r =
        test::run_cli("bake " + test::shell_quote(other) + " " + test::shell_quote(one) + " " + test::shell_quote(two) + " -o " + test::shell_quote(t.file("root")), t);
    EXPECT_EQ(r.code, 2);
    ASSERT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(one + " and " + two), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(t.file("root")));
}

TEST(cli_batch, a_failed_project_is_named_once_and_the_others_still_bake) {
    test::TempDir t;
    const std::string good1 = duck(t, "good1.json", "0.1,0.9,0.5");
    t.write("broken.json", std::string("{ \"version\": 1, "));
    const std::string nodetail = project(t, "nodetail.json", "Duck/Duck.glb",
                                         "details/absent.png", "0.1,0.9,0.5", "0.5,0.5,0.8");
    const std::string good2 = box(t, "good2.json");
    const std::string list = "bake " + test::shell_quote(good1) + " " + test::shell_quote(t.file("broken.json")) + " " +
                             test::shell_quote(nodetail) + " " + test::shell_quote(good2) + " --jobs 2 -o " + test::shell_quote(t.file("root"));
    Result r = test::run_cli(list, t);
    EXPECT_EQ(r.code, 4) << r.err;
    EXPECT_TRUE(fs::exists(t.file("root/good1/Duck_image0.png")));
    EXPECT_TRUE(fs::exists(t.file("root/good2/CesiumLogoFlat.png")));
    EXPECT_FALSE(fs::exists(t.file("root/broken")));
    EXPECT_FALSE(fs::exists(t.file("root/nodetail")));
    // One line per failure, naming the project and the file at fault; the summary names both.
    EXPECT_EQ(count_lines_with(r.err, "failed " + t.file("broken.json") + ": "), 1) << r.err;
    EXPECT_EQ(count_lines_with(r.err, "broken.json: "), 1) << r.err;
    EXPECT_EQ(count_lines_with(r.err, "failed " + nodetail + ": "), 1) << r.err;
    EXPECT_EQ(count_lines_with(r.err, "absent.png"), 1) << r.err;
    const std::string last = lines_of(r.err).back();
    EXPECT_NE(last.find("2 baked, 0 skipped (up to date), 2 failed"), std::string::npos) << last;
    EXPECT_NE(last.find(t.file("broken.json")), std::string::npos) << last;
    EXPECT_NE(last.find(nodetail), std::string::npos) << last;

    // --json: one line per project as it finishes, then the summary line.
    r = test::run_cli(list + " --json --force", t);
    EXPECT_EQ(r.code, 4);
    const std::vector<std::string> out = lines_of(r.out);
    ASSERT_EQ(out.size(), 5u) << r.out;
    std::map<std::string, nlohmann::json> by_project;
    for (std::size_t i = 0; i < 4; ++i) {
        const nlohmann::json j = nlohmann::json::parse(out[i]);
        by_project[j["project"].get<std::string>()] = j;
    }
    ASSERT_EQ(by_project.size(), 4u);
    EXPECT_EQ(by_project[good1]["status"], "baked");
    EXPECT_EQ(by_project[good1]["ok"], true);
    EXPECT_EQ(by_project[good1]["outputs"].size(), 1u);
    EXPECT_EQ(by_project[good1]["out"], t.file("root/good1"));
    EXPECT_EQ(by_project[t.file("broken.json")]["status"], "failed");
    EXPECT_EQ(by_project[t.file("broken.json")]["exitCode"], 3);
    EXPECT_EQ(by_project[nodetail]["status"], "failed");
    EXPECT_NE(by_project[nodetail]["error"].get<std::string>().find("absent.png"),
              std::string::npos);
    const nlohmann::json summary = nlohmann::json::parse(out[4]);
    EXPECT_EQ(summary["baked"], 2);
    EXPECT_EQ(summary["failed"].size(), 2u);
}

TEST(cli_batch, fail_fast_starts_nothing_after_the_first_failure) {
    test::TempDir t;
    const std::string good1 = duck(t, "good1.json", "0.1,0.9,0.5");
    const std::string bad = project(t, "bad.json", "Duck/Duck.glb", "details/absent.png",
                                    "0.1,0.9,0.5", "0.5,0.5,0.8");
    const std::string good2 = box(t, "good2.json");
    const Result r = test::run_cli("bake " + test::shell_quote(good1) + " " + test::shell_quote(bad) + " " + test::shell_quote(good2) +
                             " --jobs 1 --fail-fast -o " + test::shell_quote(t.file("root")),
                         t);
    EXPECT_EQ(r.code, 4) << r.err;
    EXPECT_TRUE(fs::exists(t.file("root/good1/Duck_image0.png")));
    EXPECT_FALSE(fs::exists(t.file("root/good2")));
    EXPECT_NE(r.err.find("1 baked, 0 skipped (up to date), 1 failed, 1 not started (--fail-fast)"),
              std::string::npos)
        << r.err;
    // A project file that does not parse stops the batch before any bake.
    t.write("broken.json", std::string("{"));
    const Result p = test::run_cli("bake " + test::shell_quote(good2) + " " + test::shell_quote(t.file("broken.json")) +
                             " --fail-fast -o " + test::shell_quote(t.file("root2")),
                         t);
    EXPECT_EQ(p.code, 4);
    EXPECT_FALSE(fs::exists(t.file("root2")));
}

TEST(cli_batch, up_to_date_projects_are_skipped_unless_forced) {
    test::TempDir t;
    // Its own copy of the detail, so the test can change it.
    fs::copy_file(test::asset("details/orientation_F.png"), t.file("F.png"));
    t.write("mine.json", std::string(R"({"version": 1, "model": ")") +
                             test::asset("Duck/Duck.glb") +
                             R"(", "stitches": [{"name": "s", "detail": "F.png",
        "center": [0.1, 0.9, 0.5], "rotation": [0, 0, 0, 1], "size": [0.5, 0.5, 0.8]}]})");
    const std::string other = box(t, "other.json");
    const std::string cmd =
        "bake " + test::shell_quote(t.file("mine.json")) + " " + test::shell_quote(other) + " --json -o " + test::shell_quote(t.file("root"));
    const auto statuses = [](const Result& r) {
        std::map<std::string, std::string> s;
        for (const std::string& l : lines_of(r.out)) {
            const nlohmann::json j = nlohmann::json::parse(l);
            if (j.contains("status"))
                s[fs::path(j["project"].get<std::string>()).stem().string()] = j["status"];
        }
        return s;
    };
    Result r = test::run_cli(cmd, t);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(statuses(r), (std::map<std::string, std::string>{{"mine", "baked"},
                                                               {"other", "baked"}}));
    const auto first = tree(t.file("root"));
    const auto stamp = fs::last_write_time(t.file("root/mine/Duck_image0.png"));
    r = test::run_cli(cmd, t);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(statuses(r), (std::map<std::string, std::string>{{"mine", "skipped"},
                                                               {"other", "skipped"}}));
    EXPECT_EQ(fs::last_write_time(t.file("root/mine/Duck_image0.png")), stamp);
    EXPECT_EQ(tree(t.file("root")), first);
    // A changed input (the detail, newer than the outputs) re-bakes only its project.
    fs::last_write_time(t.file("F.png"), fs::file_time_type::clock::now() + std::chrono::hours(1));
    r = test::run_cli(cmd, t);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(statuses(r), (std::map<std::string, std::string>{{"mine", "baked"},
                                                               {"other", "skipped"}}));
    // So does a deleted output.
    fs::remove(t.file("root/other/CesiumLogoFlat.png"));
    fs::last_write_time(t.file("F.png"), fs::file_time_type::clock::now() - std::chrono::hours(1));
    r = test::run_cli(cmd, t);
    EXPECT_EQ(statuses(r), (std::map<std::string, std::string>{{"mine", "skipped"},
                                                               {"other", "baked"}}));
    EXPECT_EQ(tree(t.file("root")).size(), first.size());
    // --force bakes everything again, to the same bytes.
    r = test::run_cli(cmd + " --force", t);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(statuses(r), (std::map<std::string, std::string>{{"mine", "baked"},
                                                               {"other", "baked"}}));
    EXPECT_EQ(bytes_of(t.file("root/mine/Duck_image0.png")), first.at("mine/Duck_image0.png"));
    EXPECT_EQ(bytes_of(t.file("root/other/CesiumLogoFlat.png")),
              first.at("other/CesiumLogoFlat.png"));
}

TEST(cli_batch, a_project_whose_folder_would_be_its_sources_fails_alone_and_sources_stay) {
    test::TempDir t;
    // OUT_ROOT/box is the folder of box.json's model and texture.
    fs::create_directories(t.file("box"));
    for (const char* f : {"BoxTextured.gltf", "BoxTextured0.bin", "CesiumLogoFlat.png"})
        fs::copy_file(test::asset(std::string("BoxTextured/") + f), t.file(std::string("box/") + f));
    t.write("box.json", std::string(R"({"version": 1, "model": "box/BoxTextured.gltf",
        "stitches": [{"name": "s", "detail": ")") +
                            test::asset("details/orientation_F.png") +
                            R"(", "center": [0, 0, 0.5], "rotation": [0, 0, 0, 1],
        "size": [1, 1, 0.2]}]})");
    const auto sources = tree(t.file("box"));
    const std::string other = duck(t, "duck.json", "0.1,0.9,0.5");
    const Result r =
        test::run_cli("bake " + test::shell_quote(t.file("box.json")) + " " + test::shell_quote(other) + " -o " + test::shell_quote(t.path()), t);
    EXPECT_EQ(r.code, 4) << r.err;
    EXPECT_EQ(count_lines_with(r.err, "folder of the source files"), 1) << r.err;
    EXPECT_EQ(tree(t.file("box")), sources);
    EXPECT_TRUE(fs::exists(t.file("duck/Duck_image0.png")));
}

// A batch killed (SIGKILL) at moments spread over its run leaves, under every final name, either
// nothing or the complete texture, byte for byte, beside at most hidden temporary files; a bake
// record never names a texture that is not there. The next run finishes the rest.
TEST(cli_batch, a_killed_batch_leaves_complete_files_and_the_next_run_finishes) {
    test::TempDir t;
    std::vector<std::string> projects;
    for (int i = 0; i < 4; ++i) {
        projects.push_back(i % 2 ? box(t, "p" + std::to_string(i) + ".json")
                                 : duck(t, "p" + std::to_string(i) + ".json", "0.1,0.9,0.5"));
    }
    std::string args;
    for (const std::string& p : projects) args += " " + test::shell_quote(p);
    const auto start = std::chrono::steady_clock::now();
    const Result whole = test::run_cli("bake" + args + " -o " + test::shell_quote(t.file("whole")), t);
    ASSERT_EQ(whole.code, 0) << whole.err;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    int partial = 0;
    for (int k = 0; k < 3; ++k) {
        const std::string root = t.file("root" + std::to_string(k));
        const pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            if (!std::freopen("/dev/null", "w", stderr)) _exit(126);
            std::vector<std::string> argv = {TEXSTITCH_EXE, "bake"};
            argv.insert(argv.end(), projects.begin(), projects.end());
            argv.insert(argv.end(), {"--jobs", "2", "-o", root});
            std::vector<char*> c;
            for (std::string& s : argv) c.push_back(s.data());
            c.push_back(nullptr);
            execv(TEXSTITCH_EXE, c.data());
            _exit(127);
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(seconds * (0.2 + 0.3 * k)));
        kill(pid, SIGKILL);
        int status = 0;
        waitpid(pid, &status, 0);
        for (const std::string& p : projects) {
            const std::string stem = fs::path(p).stem().string();
            const auto want = textures(t.file("whole/" + stem));
            const std::string dir = root + "/" + stem;
            const auto got = tree(dir);
            for (const auto& [name, bytes] : got) {
                if (name == ".texstitch-bake.json") continue;
                if (name[0] == '.') {  // a write cut short: only its temporary file
                    EXPECT_NE(name.find(".tmp-"), std::string::npos) << name;
                    continue;
                }
                ASSERT_TRUE(want.count(name)) << name;
                EXPECT_EQ(bytes, want.at(name)) << dir << "/" << name << " is not complete";
            }
            if (got.count(".texstitch-bake.json")) {  // recorded: then every texture is there
                for (const auto& [name, bytes] : want) EXPECT_TRUE(got.count(name)) << name;
            }
            partial += !got.count(".texstitch-bake.json");
        }
        // The next run bakes what is missing and ends with everything complete.
        const Result again = test::run_cli("bake" + args + " -o " + test::shell_quote(root), t);
        ASSERT_EQ(again.code, 0) << again.err;
        for (const std::string& p : projects) {
            const std::string stem = fs::path(p).stem().string();
            EXPECT_EQ(textures(root + "/" + stem), textures(t.file("whole/" + stem)));
        }
    }
    RecordProperty("projects_cut_short", partial);
}

}  // namespace
}  // namespace texstitch
