// The small file helpers every loader and writer uses (io/src/files.cpp): whole-file reads and
// their limit, atomic writes, temporary names, same-file checks, uris and names.
#include <gtest/gtest.h>

#include <filesystem>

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
