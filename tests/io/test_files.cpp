// The small file helpers every loader and writer uses (io/src/files.cpp): whole-file reads and
// their limit, atomic writes, temporary names, same-file checks, uris and names.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "support/temp_dir.h"
#include "texstitch/io/files.h"

namespace texstitch {
namespace {

namespace fs = std::filesystem;

TEST(files, read_file_reads_every_byte_and_names_what_is_wrong) {
    test::TempDir dir;
    const std::vector<std::uint8_t> bytes = {0, 1, 2, 10, 13, 26, 127, 128, 255};
    dir.write("a.bin", bytes);
    std::vector<std::uint8_t> back = {7};
    ASSERT_EQ(io::read_file(dir.file("a.bin"), &back), "");
    EXPECT_EQ(back, bytes);
    dir.write("empty.bin", std::string());
    ASSERT_EQ(io::read_file(dir.file("empty.bin"), &back), "");
    EXPECT_TRUE(back.empty());
    EXPECT_EQ(io::read_file(dir.file("absent.bin"), &back),
              dir.file("absent.bin") + ": file not found");
    EXPECT_EQ(io::read_file(dir.path(), &back), dir.path() + ": is a directory, not a file");
    // 9 bytes against a limit of 8: refused before reading.
    const std::string e = io::read_file(dir.file("a.bin"), &back, 8);
    EXPECT_EQ(e.rfind(dir.file("a.bin") + ": file is larger than the ", 0), 0u) << e;
    EXPECT_EQ(io::read_file(dir.file("a.bin"), &back, 9), "");
}

TEST(files, write_file_atomic_replaces_the_whole_file_and_leaves_no_temporary) {
    test::TempDir dir;
    const std::string path = dir.file("f.bin");
    ASSERT_EQ(io::write_file_atomic(path, {1, 2, 3, 4, 5, 6}), "");
    ASSERT_EQ(io::write_file_atomic(path, {9, 8}), "");
    std::vector<std::uint8_t> back;
    ASSERT_EQ(io::read_file(path, &back), "");
    EXPECT_EQ(back, (std::vector<std::uint8_t>{9, 8}));
    EXPECT_EQ(dir.files(), std::vector<std::string>{"f.bin"});
    // A folder that does not exist: an error naming the file, and nothing appears.
    const std::string nowhere = dir.file("no/f.bin");
    const std::string e = io::write_file_atomic(nowhere, {1});
    EXPECT_EQ(e.rfind(nowhere + ": cannot create a file there (", 0), 0u) << e;
    EXPECT_EQ(dir.files(), std::vector<std::string>{"f.bin"});
}

std::vector<std::uint8_t> noise(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<std::uint8_t> v(n);
    for (auto& b : v) b = static_cast<std::uint8_t>(rng());
    return v;
}

std::vector<std::uint8_t> bytes_of(const std::string& path) {
    std::vector<std::uint8_t> b;
    EXPECT_EQ(io::read_file(path, &b), "") << path;
    return b;
}

using Kind = io::WriteFault::Kind;

io::WriteFault fault(Kind kind, std::uint64_t bytes = 0, int skip = 0) {
    io::WriteFault f;
    f.kind = kind;
    f.bytes = bytes;
    f.skip = skip;
    return f;
}

// Every failing fault, at every interesting byte count (none, one, a chunk's edge, mid-file, the
// whole file, past it): the write reports an error naming the file, the old file keeps every
// byte, a destination that did not exist still does not, and no temporary is left.
TEST(files, every_failed_write_leaves_the_old_file_and_no_temporary) {
    test::TempDir dir;
    const std::string path = dir.file("f.bin");
    const std::vector<std::uint8_t> old_bytes = noise(200000, 1), new_bytes = noise(300000, 2);
    std::vector<io::WriteFault> faults;
    for (std::uint64_t n : {0ull, 1ull, 65535ull, 65536ull, 65537ull, 150000ull, 300000ull,
                            1000000000ull})
        faults.push_back(fault(Kind::fail_after_bytes, n));
    faults.push_back(fault(Kind::fail_before_fsync));
    faults.push_back(fault(Kind::fail_before_rename));
    for (const io::WriteFault& f : faults) {
        dir.write("f.bin", old_bytes);
        io::set_write_fault(f);
        const std::string e = io::write_file_atomic(path, new_bytes);
        EXPECT_EQ(io::write_faults_fired(), 1);
        EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
        EXPECT_EQ(bytes_of(path), old_bytes) << e;
        EXPECT_EQ(dir.files(), std::vector<std::string>{"f.bin"}) << e;
        // Nothing there before: nothing there after.
        io::set_write_fault(f);
        EXPECT_NE(io::write_file_atomic(dir.file("g.bin"), new_bytes), "");
        EXPECT_EQ(dir.files(), std::vector<std::string>{"f.bin"}) << e;
    }
    // `skip` lets that many writes through: the next one faults, the one after it does not.
    io::set_write_fault(fault(Kind::fail_before_rename, 0, 2));
    EXPECT_EQ(io::write_file_atomic(path, {1}), "");
    EXPECT_EQ(io::write_file_atomic(path, {2}), "");
    EXPECT_NE(io::write_file_atomic(path, {3}), "");
    EXPECT_EQ(bytes_of(path), std::vector<std::uint8_t>{2});
    EXPECT_EQ(io::write_file_atomic(path, new_bytes), "");
    EXPECT_EQ(bytes_of(path), new_bytes);
    EXPECT_EQ(io::write_faults_fired(), 1);
    io::set_write_fault({});
}

// A process that dies mid-write (SIGKILL from inside the write, after N bytes, before the fsync,
// before the rename) leaves the old file byte for byte and its temporary: a prefix of the new
// bytes, in a hidden file named for this destination. The next write of the same file removes
// temporaries of its own name once they are older than kStaleTempAge, and nothing else.
TEST(files, a_write_killed_midway_leaves_the_old_file_and_the_next_one_cleans_up) {
    const std::vector<std::uint8_t> old_bytes = noise(100000, 3), new_bytes = noise(250000, 4);
    for (const io::WriteFault& f :
         {fault(Kind::abort_after_bytes, 0), fault(Kind::abort_after_bytes, 70000),
          fault(Kind::abort_after_bytes, 250000), fault(Kind::abort_before_fsync),
          fault(Kind::abort_before_rename)}) {
        test::TempDir dir;
        const std::string path = dir.file("f.bin");
        dir.write("f.bin", old_bytes);
        const pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            io::set_write_fault(f);
            io::write_file_atomic(path, new_bytes);
            _exit(0);  // the fault did not fire
        }
        int status = 0;
        waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
        EXPECT_EQ(bytes_of(path), old_bytes);
        std::vector<std::string> temps;
        for (const std::string& name : dir.files())
            if (name != "f.bin") temps.push_back(name);
        ASSERT_EQ(temps.size(), 1u);
        EXPECT_TRUE(io::is_temp_name_for(path, temps[0])) << temps[0];
        EXPECT_EQ(temps[0].rfind(".f.tmp-" + std::to_string(pid) + "-", 0), 0u) << temps[0];
        const std::vector<std::uint8_t> left = bytes_of(dir.file(temps[0]));
        const std::size_t expect_size =
            f.kind == Kind::abort_after_bytes ? static_cast<std::size_t>(f.bytes) : new_bytes.size();
        ASSERT_EQ(left.size(), expect_size);
        EXPECT_TRUE(std::equal(left.begin(), left.end(), new_bytes.begin()));

        // A young temporary (a write in progress elsewhere) is not touched by the next write...
        ASSERT_EQ(io::write_file_atomic(path, old_bytes), "");
        EXPECT_TRUE(fs::exists(dir.file(temps[0])));
        // ... an old one is; so are none of the look-alikes, however old.
        const auto long_ago = fs::file_time_type::clock::now() - std::chrono::hours(1);
        const std::vector<std::string> others = {
            ".f.tmp-12-x.bin", "f.tmp-12-3.bin", ".g.tmp-12-3.bin", ".f.tmp-12-3.png",
            ".f.tmp-12-3.bin.keep", ".f.tmp--3.bin", ".f.tmp-12-.bin", ".ff.tmp-1-2.bin"};
        for (const std::string& o : others) {
            dir.write(o, std::string("someone else's"));
            fs::last_write_time(dir.file(o), long_ago);
            EXPECT_FALSE(io::is_temp_name_for(path, o)) << o;
        }
        dir.write(".f.tmp-99-7.bin", std::string("a young one"));
        fs::last_write_time(dir.file(temps[0]), long_ago);
        ASSERT_EQ(io::write_file_atomic(path, new_bytes), "");
        EXPECT_EQ(bytes_of(path), new_bytes);
        EXPECT_FALSE(fs::exists(dir.file(temps[0])));
        EXPECT_TRUE(fs::exists(dir.file(".f.tmp-99-7.bin")));
        for (const std::string& o : others) EXPECT_TRUE(fs::exists(dir.file(o))) << o;
    }
}

TEST(files, write_faults_parse_from_their_spelling) {
    io::WriteFault f;
    ASSERT_EQ(io::parse_write_fault("abort-after:4096,skip:2,slow:5", &f), "");
    EXPECT_EQ(f.kind, Kind::abort_after_bytes);
    EXPECT_EQ(f.bytes, 4096u);
    EXPECT_EQ(f.skip, 2);
    EXPECT_EQ(f.slow_ms, 5);
    ASSERT_EQ(io::parse_write_fault("fail-before-rename", &f), "");
    EXPECT_EQ(f.kind, Kind::fail_before_rename);
    EXPECT_EQ(f.skip, 0);
    ASSERT_EQ(io::parse_write_fault("none,slow:30", &f), "");
    EXPECT_EQ(f.kind, Kind::none);
    EXPECT_EQ(f.slow_ms, 30);
    for (const char* bad : {"", "fail-after", "fail-before-fsync:3", "abort-after:x", "skip:1",
                            "none,skip", "none,fast:1", "explode"})
        EXPECT_NE(io::parse_write_fault(bad, &f), "") << bad;
}

TEST(files, temporary_paths_sit_beside_keep_the_extension_and_differ) {
    const std::string a = io::temp_path_beside("/x/y/tex.png");
    const std::string b = io::temp_path_beside("/x/y/tex.png");
    EXPECT_NE(a, b);
    for (const std::string& t : {a, b}) {
        EXPECT_EQ(fs::path(t).parent_path(), "/x/y") << t;
        EXPECT_EQ(fs::path(t).extension(), ".png") << t;
        EXPECT_EQ(fs::path(t).filename().string().rfind(".tex.tmp-", 0), 0u) << t;
    }
}

TEST(files, same_file_sees_through_links_and_dots_and_needs_both_files) {
    test::TempDir dir;
    dir.write("a.png", std::string("a"));
    dir.write("b.png", std::string("a"));
    fs::create_symlink(dir.file("a.png"), dir.file("link.png"));
    EXPECT_TRUE(io::same_file(dir.file("a.png"), dir.file("link.png")));
    EXPECT_TRUE(io::same_file(dir.file("a.png"), dir.path() + "/./a.png"));
    EXPECT_FALSE(io::same_file(dir.file("a.png"), dir.file("b.png")));  // same bytes, two files
    EXPECT_FALSE(io::same_file(dir.file("a.png"), dir.file("absent.png")));
    EXPECT_FALSE(io::same_file(dir.file("absent.png"), dir.file("absent.png")));
}

TEST(files, uris_decode_their_percent_escapes_only) {
    EXPECT_EQ(io::uri_decode("my%20file.png"), "my file.png");
    EXPECT_EQ(io::uri_decode("%41%62%2fc"), "Ab/c");
    EXPECT_EQ(io::uri_decode("textures/a.png"), "textures/a.png");
    // Not escapes: kept as written.
    EXPECT_EQ(io::uri_decode("100%"), "100%");
    EXPECT_EQ(io::uri_decode("a%4"), "a%4");
    EXPECT_EQ(io::uri_decode("%zz.png"), "%zz.png");
}

TEST(files, names_and_extensions) {
    EXPECT_EQ(io::file_name("dir/sub/a.png"), "a.png");
    EXPECT_EQ(io::file_name("a.png"), "a.png");
    EXPECT_EQ(io::lower_extension("dir/TEX.PNG"), ".png");
    EXPECT_EQ(io::lower_extension("model.GlB"), ".glb");
    EXPECT_EQ(io::lower_extension("dir.v2/noext"), "");
}

}  // namespace
}  // namespace texstitch
