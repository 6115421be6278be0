// Image reading and writing: formats, bit depths, channel counts, encodings, atomic writes and
// every error path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>

#include "support/scenes.h"
#include "support/temp_dir.h"
#include "support/write_faults.h"
#include "texstitch/io/files.h"
#include "texstitch/io/image_io.h"

namespace texstitch {
namespace {

Image make(int channels, PixelType type) {
    Image img;
    img.width = 13;
    img.height = 7;
    img.channels = channels;
    img.type = type;
    img.encoding = type == PixelType::F32 ? Encoding::Linear : Encoding::SRGB;
    img.pixels.resize(static_cast<std::size_t>(13 * 7 * channels) *
                      static_cast<std::size_t>(bytes_per_channel(type)));
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = static_cast<std::uint8_t>(i * 37 + 11);
    if (type == PixelType::F32) {
        float* f = reinterpret_cast<float*>(img.pixels.data());
        for (std::size_t i = 0; i < img.pixels.size() / 4; ++i)
            f[i] = static_cast<float>(i % 17) / 16.0f;  // exact in half
    }
    return img;
}

struct FormatCase {
    const char* ext;
    const char* file_type;
    PixelType type;
    bool lossless;
};

TEST(image_io, every_format_keeps_its_depth_channels_and_pixels) {
    const FormatCase cases[] = {
        {".png", "uint8", PixelType::U8, true},   {".png", "uint16", PixelType::U16, true},
        {".tga", "uint8", PixelType::U8, true},   {".tif", "uint8", PixelType::U8, true},
        {".tif", "uint16", PixelType::U16, true}, {".exr", "half", PixelType::F32, true},
        {".exr", "float", PixelType::F32, true},  {".jpg", "uint8", PixelType::U8, false},
    };
    test::TempDir dir;
    for (const FormatCase& c : cases) {
        for (int channels = 1; channels <= 4; ++channels) {
            if (std::string(c.ext) == ".jpg" && (channels == 2 || channels == 4))
                continue;                                                 // JPEG has no alpha
            if (std::string(c.ext) == ".tga" && channels == 2) continue;  // TGA has no grey+alpha
            const Image img = make(channels, c.type);
            io::ImageFileInfo like;
            like.file_type = c.file_type;
            const std::string path =
                dir.file("img" + std::to_string(channels) + c.file_type + c.ext);
            ASSERT_EQ(io::write_image_atomic(path, img, like), "") << path;
            Image back;
            io::ImageFileInfo info;
            ASSERT_EQ(io::read_image(path, &back, &info), "") << path;
            EXPECT_EQ(info.file_type, c.file_type) << path;
            EXPECT_EQ(back.channels, channels) << path;
            EXPECT_EQ(back.type, c.type) << path;
            EXPECT_EQ(back.width, 13);
            if (c.lossless) {
                EXPECT_TRUE(back.pixels == img.pixels) << path;
            }
        }
    }
    // No temporary files are left behind.
    for (const std::string& f : dir.files()) EXPECT_EQ(f.find(".tmp-"), std::string::npos) << f;
}

TEST(image_io, reads_the_shared_details_including_palette_png_and_16_bit_grey) {
    Image img;
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_image(test::asset("details/gameicon_wrench.png"), &img, &info), "");
    EXPECT_EQ(img.channels, 4) << "palette + tRNS expands to RGBA";
    ASSERT_EQ(io::read_image(test::asset("details/scar_height.png"), &img, &info), "");
    EXPECT_EQ(img.channels, 1);
    EXPECT_EQ(img.type, PixelType::U16);
    ASSERT_EQ(io::read_image(test::asset("details/crosshairs_tilesheet_white.png"), &img, &info),
              "");
    EXPECT_EQ(img.width, 1375);
    EXPECT_EQ(img.encoding, Encoding::SRGB);
}

TEST(image_io, float_files_are_linear_and_8_bit_files_are_srgb) {
    test::TempDir dir;
    io::ImageFileInfo like;
    like.file_type = "half";
    ASSERT_EQ(io::write_image_atomic(dir.file("a.exr"), make(3, PixelType::F32), like), "");
    Image img;
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_image(dir.file("a.exr"), &img, &info), "");
    EXPECT_EQ(img.encoding, Encoding::Linear);
    like.file_type = "uint8";
    ASSERT_EQ(io::write_image_atomic(dir.file("a.png"), make(3, PixelType::U8), like), "");
    ASSERT_EQ(io::read_image(dir.file("a.png"), &img, &info), "");
    EXPECT_EQ(img.encoding, Encoding::SRGB);
}

TEST(image_io, bad_images_get_one_line_errors_naming_the_file) {
    test::TempDir dir;
    dir.write("garbage.png", std::string("this is not a png at all"));
    Image img;
    io::ImageFileInfo info;
    std::string e = io::read_image(dir.file("garbage.png"), &img, &info);
    EXPECT_NE(e.find("garbage.png"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    // A truncated PNG: a real file cut in half.
    std::vector<std::uint8_t> bytes;
    ASSERT_EQ(io::read_file(test::asset("details/orientation_F.png"), &bytes), "");
    bytes.resize(bytes.size() / 2);
    dir.write("half.png", bytes);
    e = io::read_image(dir.file("half.png"), &img, &info);
    EXPECT_NE(e.find("half.png"), std::string::npos) << e;
    e = io::read_image(dir.file("missing.png"), &img, &info);
    EXPECT_NE(e.find("not found"), std::string::npos) << e;
    // Over the size limit.
    io::ImageLimits small;
    small.max_dimension = 100;
    e = io::read_image(test::asset("details/orientation_F.png"), &img, &info, small);
    EXPECT_NE(e.find("size limit"), std::string::npos) << e;
    // In memory too.
    e = io::read_image(std::vector<std::uint8_t>{1, 2, 3}, "embedded.png", &img, &info);
    EXPECT_NE(e.find("embedded.png"), std::string::npos) << e;
}

TEST(image_io, a_failed_write_leaves_the_previous_file_intact) {
    test::TempDir dir;
    const std::string path = dir.file("keep.png");
    io::ImageFileInfo like;
    like.file_type = "uint8";
    const Image first = make(3, PixelType::U8);
    ASSERT_EQ(io::write_image_atomic(path, first, like), "");
    std::vector<std::uint8_t> before;
    ASSERT_EQ(io::read_file(path, &before), "");
    Image broken = first;
    broken.pixels.resize(5);  // inconsistent: must be refused before anything is written
    EXPECT_NE(io::write_image_atomic(path, broken, like), "");
    std::vector<std::uint8_t> after;
    ASSERT_EQ(io::read_file(path, &after), "");
    EXPECT_EQ(before, after);
    // A folder that does not exist: an error, and nothing appears.
    EXPECT_NE(io::write_image_atomic(dir.file("no/such/dir/x.png"), first, like), "");
    EXPECT_EQ(dir.files().size(), 1u);
}

// Colour-space tags survive a write in every format; an sRGB TIFF (which carries an EXIF
// directory) once came back unreadable when TIFFs were encoded in memory.
TEST(image_io, colour_space_tags_survive_a_write_in_every_format) {
    test::TempDir dir;
    for (const char* ext : {".png", ".jpg", ".tga", ".tif"}) {
        const std::string path = dir.file(std::string("srgb") + ext);
        io::ImageFileInfo like;
        like.file_type = "uint8";
        like.colour_space = "sRGB";
        like.format = std::string(ext) == ".jpg" ? "jpeg" : "";
        ASSERT_EQ(io::write_image_atomic(path, make(3, PixelType::U8), like), "") << ext;
        Image back;
        io::ImageFileInfo info;
        ASSERT_EQ(io::read_image(path, &back, &info), "") << ext;
        // TGA has no tag for it; read back as sRGB all the same, as any untagged 8-bit file.
        if (std::string(ext) != ".tga") {
            EXPECT_EQ(info.colour_space, "sRGB") << ext;
        }
        EXPECT_EQ(back.encoding, Encoding::SRGB) << ext;
        if (std::string(ext) != ".jpg") {
            EXPECT_EQ(back.pixels, make(3, PixelType::U8).pixels) << ext;
        }
    }
    EXPECT_EQ(dir.files().size(), 4u) << "a scratch file was left";
}

// The texture writer under every injected fault, in every format texstitch writes: the texture is
// its old file or the complete new one, and a failed write leaves no temporary. PNG also dies
// mid-write in a forked child (the others' encoders may use a thread pool a child lacks).
TEST(image_io, every_fault_leaves_the_old_texture_or_the_new_one) {
    const FormatCase cases[] = {
        {".png", "uint8", PixelType::U8, true},   {".png", "uint16", PixelType::U16, true},
        {".tga", "uint8", PixelType::U8, true},   {".tif", "uint16", PixelType::U16, true},
        {".exr", "half", PixelType::F32, true},   {".jpg", "uint8", PixelType::U8, false},
    };
    for (const FormatCase& c : cases) {
        test::TempDir dir;
        const std::string path = dir.file(std::string("tex") + c.ext);
        io::ImageFileInfo like;
        like.file_type = c.file_type;
        like.format = std::string(c.ext) == ".jpg" ? "jpeg" : "";
        Image old_image = make(3, c.type), new_image = make(3, c.type);
        for (auto& b : old_image.pixels) b = static_cast<std::uint8_t>(b ^ 0x40);
        std::vector<std::uint8_t> old_bytes;
        ASSERT_EQ(io::encode_image(path, old_image, like, &old_bytes), "");
        // OpenImageIO stamps a TIFF and an EXR with the time it was written
        // ("YYYY:MM:DD HH:MM:SS"): a second apart, two encodings of one image differ there only.
        const auto without_time = [](const std::vector<std::uint8_t>& b) {
            std::vector<std::uint8_t> out = b;
            const char* shape = "dddd:dd:dd dd:dd:dd";
            for (std::size_t i = 0; i + 19 <= out.size(); ++i) {
                bool match = true;
                for (std::size_t k = 0; k < 19 && match; ++k)
                    match = shape[k] == 'd' ? std::isdigit(out[i + k]) != 0 : out[i + k] == shape[k];
                if (match) std::fill(out.begin() + static_cast<std::ptrdiff_t>(i),
                                     out.begin() + static_cast<std::ptrdiff_t>(i + 19), '0');
            }
            return out;
        };
        const test::SweepResult r = test::sweep_write_faults(
            dir.path(), {path}, [&] { dir.write(io::file_name(path), old_bytes); },
            [&] { return io::write_image_atomic(path, new_image, like); },
            std::string(c.ext) == ".png",
            std::string(c.ext) == ".tif" || std::string(c.ext) == ".exr" ? test::Normalize(without_time)
                                                                        : test::Normalize());
        EXPECT_EQ(r.writes, 1) << c.ext;
    }
}

}  // namespace
}  // namespace texstitch
