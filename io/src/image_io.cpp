#include "texstitch/io/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>

#include "texstitch/io/files.h"

namespace texstitch::io {

namespace {

std::string oiio_error(const std::string& name, const std::string& what,
                       const std::string& detail) {
    std::string d = detail;
    while (!d.empty() && (d.back() == '\n' || d.back() == ' ')) d.pop_back();
    for (char& c : d) {
        if (c == '\n') c = ' ';
    }
    return name + ": " + what + (d.empty() ? "" : " (" + d + ")");
}

// libpng reports a corrupt file on standard error by itself ("libpng error: ...") before
// OpenImageIO hands texstitch the same text as an error; the artist and a pipeline script get
// texstitch's one line, so the library's own print is swallowed while a file is decoded. Standard
// error is redirected for the process, so decodes (and anything else writing there meanwhile)
// take turns.
class QuietStderr {
  public:
    QuietStderr() {
        mutex().lock();
        std::fflush(stderr);
        saved_ = ::dup(2);
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
        if (null >= 0) ::close(null);
    }
    ~QuietStderr() {
        std::fflush(stderr);
        if (saved_ >= 0) {
            ::dup2(saved_, 2);
            ::close(saved_);
        }
        mutex().unlock();
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

  private:
    static std::recursive_mutex& mutex() {
        static std::recursive_mutex m;
        return m;
    }
    int saved_ = -1;
};

bool is_linear_name(const std::string& cs) {
    return cs == "Linear" || cs == "linear" || cs == "scene_linear" || cs == "lin_srgb" ||
           cs == "lin_rec709" || cs == "ACEScg" || cs == "Raw" || cs == "raw";
}

std::string open_input(const std::string& name, OIIO::Filesystem::IOProxy* proxy,
                       std::unique_ptr<OIIO::ImageInput>* in) {
    // Keep alpha straight, as files store it: OpenImageIO would otherwise premultiply on read
    // (and un-premultiply on write), which changes the bytes of every RGBA texture.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    if (proxy) config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    {
        QuietStderr quiet;
        *in = OIIO::ImageInput::open(name, &config, proxy);
    }
    if (!*in) return oiio_error(name, "not a readable image", OIIO::geterror());
    return {};
}

void fill_info(const OIIO::ImageInput& in, const std::string& name, ImageFileInfo* info) {
    const OIIO::ImageSpec& spec = in.spec();
    info->format = in.format_name();
    info->extension = lower_extension(name);
    info->file_type = spec.format.c_str();
    info->colour_space = spec.get_string_attribute("oiio:ColorSpace");
    info->width = spec.width;
    info->height = spec.height;
    info->channels = spec.nchannels;
}

std::string decode(const std::string& name, OIIO::Filesystem::IOProxy* proxy, Image* out,
                   ImageFileInfo* info, const ImageLimits& limits) {
    std::unique_ptr<OIIO::ImageInput> in;
    std::string err = open_input(name, proxy, &in);
    if (!err.empty()) return err;
    fill_info(*in, name, info);
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0) return name + ": image has no pixels";
    if (spec.width > limits.max_dimension || spec.height > limits.max_dimension ||
        static_cast<std::uint64_t>(spec.width) * static_cast<std::uint64_t>(spec.height) >
            limits.max_pixels) {
        return name + ": image is " + std::to_string(spec.width) + "x" +
               std::to_string(spec.height) + ", over the " + std::to_string(limits.max_dimension) +
               " pixel size limit";
    }
    if (spec.nchannels < 1 || spec.nchannels > 4) {
        return name + ": image has " + std::to_string(spec.nchannels) +
               " channels (1 to 4 are supported)";
    }
    if (spec.depth > 1) return name + ": volume images are not supported";
    Image img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    OIIO::TypeDesc type;
    if (spec.format == OIIO::TypeDesc::UINT8) {
        img.type = PixelType::U8;
        type = OIIO::TypeDesc::UINT8;
    } else if (spec.format == OIIO::TypeDesc::UINT16) {
        img.type = PixelType::U16;
        type = OIIO::TypeDesc::UINT16;
    } else {
        img.type = PixelType::F32;
        type = OIIO::TypeDesc::FLOAT;
    }
    const bool float_data = spec.format.is_floating_point();
    const std::string& cs = info->colour_space;
    img.encoding = (is_linear_name(cs) || (float_data && cs.find("sRGB") == std::string::npos))
                       ? Encoding::Linear
                       : Encoding::SRGB;
    img.pixels.resize(static_cast<std::size_t>(img.width) * img.height * pixel_bytes(img));
    bool read = false;
    {
        QuietStderr quiet;
        read = in->read_image(0, 0, 0, spec.nchannels, type, img.pixels.data());
    }
    if (!read) return oiio_error(name, "corrupt or truncated image data", in->geterror());
    in->close();
    *out = std::move(img);
    return {};
}

}  // namespace

std::string read_image_info(const std::string& path, ImageFileInfo* info) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return path + ": file not found";
    std::unique_ptr<OIIO::ImageInput> in;
    std::string err = open_input(path, nullptr, &in);
    if (!err.empty()) return err;
    fill_info(*in, path, info);
    return {};
}

std::string read_image_info(const std::vector<std::uint8_t>& bytes, const std::string& hint_name,
                            ImageFileInfo* info) {
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    std::unique_ptr<OIIO::ImageInput> in;
    std::string err = open_input(hint_name, &proxy, &in);
    if (!err.empty()) return err;
    fill_info(*in, hint_name, info);
    return {};
}

std::string read_image(const std::string& path, Image* out, ImageFileInfo* info,
                       const ImageLimits& limits) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return path + ": file not found";
    return decode(path, nullptr, out, info, limits);
}

std::string read_image(const std::vector<std::uint8_t>& bytes, const std::string& hint_name,
                       Image* out, ImageFileInfo* info, const ImageLimits& limits) {
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    return decode(hint_name, &proxy, out, info, limits);
}

std::string encode_image(const std::string& path, const Image& image, const ImageFileInfo& like,
                         std::vector<std::uint8_t>* bytes) {
    const std::string problem = validate_image(image);
    if (!problem.empty()) return path + ": " + problem;
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
    if (!out) return oiio_error(path, "no writer for this file type", OIIO::geterror());
    OIIO::TypeDesc file_type(like.file_type.empty() ? "uint8" : like.file_type.c_str());
    if (!out->supports("channelformats") && file_type == OIIO::TypeDesc::UNKNOWN)
        file_type = OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(image.width, image.height, image.channels, file_type);
    if (!like.colour_space.empty()) spec.attribute("oiio:ColorSpace", like.colour_space);
    if (like.format == "jpeg") {
        // Quality 95 without chroma subsampling: 4:2:0 would bleed neighbouring islands' colours
        // into the stamp's edges.
        spec.attribute("Compression", "jpeg:95");
        spec.attribute("jpeg:subsampling", "4:4:4");
    }
    if (image.channels == 2 || image.channels == 4) {
        spec.alpha_channel = image.channels - 1;
        spec.attribute("oiio:UnassociatedAlpha", 1);
    }
    // Encoded in memory: the file itself is written by write_file_atomic, the one write path.
    // TIFF is the exception: OpenImageIO 2.4's TIFF writer loses the main directory when it
    // writes an EXIF one (an sRGB TIFF has one) into a memory proxy, so a TIFF is encoded into a
    // scratch file of our own temporary name beside `path`, read back and removed (so is any
    // format whose writer cannot write to memory).
    const OIIO::TypeDesc mem = image.type == PixelType::U8    ? OIIO::TypeDesc::UINT8
                               : image.type == PixelType::U16 ? OIIO::TypeDesc::UINT16
                                                              : OIIO::TypeDesc::FLOAT;
    const bool via_file = std::string(out->format_name()) == "tiff" || !out->supports("ioproxy");
    std::vector<unsigned char> buffer;
    OIIO::Filesystem::IOVecOutput proxy(buffer);
    OIIO::Filesystem::IOProxy* proxy_ptr = &proxy;
    const std::string scratch = via_file ? temp_path_beside(path) : path;
    if (!via_file) spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy_ptr);
    const auto fail = [&](const std::string& detail) {
        if (via_file) std::remove(scratch.c_str());
        return oiio_error(path, "cannot encode the image", detail);
    };
    if (!out->open(scratch, spec)) return fail(out->geterror());
    const bool ok = out->write_image(mem, image.pixels.data());
    const std::string werr = ok ? std::string() : out->geterror();
    const bool closed = out->close();
    if (!ok || !closed) return fail(werr.empty() ? out->geterror() : werr);
    if (via_file) {
        const std::string err = read_file(scratch, bytes);
        std::remove(scratch.c_str());
        return err.empty() ? std::string() : path + ": cannot encode the image (" + err + ")";
    }
    bytes->assign(buffer.begin(), buffer.end());
    return {};
}

std::string write_image_atomic(const std::string& path, const Image& image,
                               const ImageFileInfo& like) {
    std::vector<std::uint8_t> bytes;
    const std::string err = encode_image(path, image, like, &bytes);
    if (!err.empty()) return err;
    return write_file_atomic(path, bytes);
}

}  // namespace texstitch::io
