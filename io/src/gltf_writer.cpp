#include "texstitch/io/gltf_writer.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <set>
#include <vector>

#include "texstitch/io/files.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace texstitch::io {

namespace {

constexpr std::uint32_t kJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBin = 0x004E4942;   // "BIN\0"

struct GltfFile {
    json doc;
    bool glb = false;
    std::vector<std::uint8_t> bin;  // a GLB's binary chunk
    bool has_bin = false;
};

std::uint32_t u32_at(const std::vector<std::uint8_t>& b, std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

std::string read_gltf(const std::string& path, GltfFile* out) {
    const std::string name = file_name(path);
    std::vector<std::uint8_t> bytes;
    std::string err = read_file(path, &bytes);
    if (!err.empty()) return err;
    std::string text;
    if (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
        out->glb = true;
        if (bytes.size() < 20) return name + ": truncated GLB header";
        const std::uint32_t length = u32_at(bytes, 8);
        if (length > bytes.size()) return name + ": truncated GLB";
        std::size_t at = 12;
        bool first = true;
        while (at + 8 <= length) {
            const std::uint32_t chunk = u32_at(bytes, at), type = u32_at(bytes, at + 4);
            if (chunk > length - at - 8)
                return name + ": a GLB chunk runs past the end of the file";
            const auto* data = bytes.data() + at + 8;
            if (first && type != kJson) return name + ": the first GLB chunk is not JSON";
            if (type == kJson && first) text.assign(reinterpret_cast<const char*>(data), chunk);
            if (type == kBin && !out->has_bin) {
                out->bin.assign(data, data + chunk);
                out->has_bin = true;
            }
            first = false;
            at += 8 + chunk;
        }
    } else {
        text.assign(bytes.begin(), bytes.end());
    }
    try {
        out->doc = json::parse(text);
    } catch (const json::parse_error& e) {
        return name + ": not valid glTF JSON (at byte " + std::to_string(e.byte) + ")";
    } catch (const json::exception&) {
        return name + ": not valid glTF JSON (a number out of range)";
    }
    if (!out->doc.is_object()) return name + ": not a glTF JSON object";
    return {};
}

// A path as a glTF uri: relative, forward slashes, spaces and the few reserved characters
// percent-encoded.
std::string to_uri(const std::string& relative) {
    std::string out;
    for (char c : fs::path(relative).generic_string()) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (std::isalnum(u) || std::strchr("-._~/!$&'()*+,;=:@", c)) {
            out += c;
        } else {
            static const char* hex = "0123456789ABCDEF";
            out += '%';
            out += hex[u >> 4];
            out += hex[u & 15];
        }
    }
    return out;
}

std::vector<std::uint8_t> pack_glb(const json& doc, const std::vector<std::uint8_t>* bin) {
    std::string text = doc.dump();
    while (text.size() % 4) text += ' ';
    std::vector<std::uint8_t> out;
    const auto put = [&](std::uint32_t v) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
        out.insert(out.end(), p, p + 4);
    };
    std::size_t bin_size = bin ? (bin->size() + 3) / 4 * 4 : 0;
    const std::size_t total = 12 + 8 + text.size() + (bin ? 8 + bin_size : 0);
    put(0x46546C67);  // "glTF"
    put(2);
    put(static_cast<std::uint32_t>(total));
    put(static_cast<std::uint32_t>(text.size()));
    put(kJson);
    out.insert(out.end(), text.begin(), text.end());
    if (bin) {
        put(static_cast<std::uint32_t>(bin_size));
        put(kBin);
        out.insert(out.end(), bin->begin(), bin->end());
        out.resize(out.size() + (bin_size - bin->size()), 0);
    }
    return out;
}

// The folders of a copy, and the files carried into the copy's folder so far.
struct CopyFolders {
    fs::path src_dir;  // the source model's folder, absolute
    fs::path out_dir;  // the copy's folder, absolute
    std::set<std::string> written;
};

// Carries the file that `entry`'s uri names (an image or a buffer) from the source's folder into
// the copy's, atomically, under the same relative uri; a uri that leaves the source's folder is
// carried under its file name and `entry`'s uri rewritten to it. data: uris, entries without a
// uri, files already carried and files that already are the destination are left alone. Returns
// "" or a one-line error naming the file.
std::string carry_file(json& entry, CopyFolders* folders) {
    if (!entry.contains("uri") || !entry["uri"].is_string()) return {};
    const std::string uri = entry["uri"].get<std::string>();
    if (uri.rfind("data:", 0) == 0) return {};
    const std::string decoded = uri_decode(uri);
    fs::path rel = fs::path(decoded).lexically_normal();
    bool inside = rel.is_relative() && !rel.empty() && *rel.begin() != "..";
    if (!inside) {
        rel = rel.filename();
        entry["uri"] = to_uri(rel.string());
    }
    const fs::path from = (folders->src_dir / decoded).lexically_normal();
    const fs::path to = (folders->out_dir / rel).lexically_normal();
    if (folders->written.count(to.string()) || same_file(from.string(), to.string())) return {};
    std::vector<std::uint8_t> bytes;
    std::string e = read_file(from.string(), &bytes);
    if (!e.empty()) return e;
    std::error_code ec;
    fs::create_directories(to.parent_path(), ec);
    e = write_file_atomic(to.string(), bytes);
    if (!e.empty()) return e;
    folders->written.insert(to.string());
    return {};
}

// Appends the encoded image in `file` to the GLB binary chunk *bin (4-byte aligned, behind a new
// buffer view on buffer 0) and points `image` at that view, keeping or setting its mimeType.
// Returns "" or the file's read error.
std::string append_image_to_bin(const std::string& file, json* doc, json& image,
                                std::vector<std::uint8_t>* bin) {
    std::vector<std::uint8_t> bytes;
    std::string err = read_file(file, &bytes);
    if (!err.empty()) return err;
    while (bin->size() % 4) bin->push_back(0);
    if (!doc->contains("bufferViews")) (*doc)["bufferViews"] = json::array();
    json view = {{"buffer", 0}, {"byteOffset", bin->size()}, {"byteLength", bytes.size()}};
    bin->insert(bin->end(), bytes.begin(), bytes.end());
    (*doc)["bufferViews"].push_back(view);
    image.erase("uri");
    image["bufferView"] = (*doc)["bufferViews"].size() - 1;
    if (!image.contains("mimeType")) {
        const std::string e = lower_extension(file);
        image["mimeType"] = e == ".png" ? "image/png" : "image/jpeg";
    }
    return {};
}

// Points `image` at the file `file` by a uri relative to the copy's folder `out_dir`, dropping
// its buffer view or data: uri. A file outside that folder is first copied into it (the copy
// stays self-contained). Returns "" or a one-line error naming the file.
std::string reference_image_file(const std::string& file, const fs::path& out_dir, json& image) {
    image.erase("bufferView");
    if (image.contains("uri") && image["uri"].is_string() &&
        image["uri"].get<std::string>().rfind("data:", 0) == 0)
        image.erase("uri");
    const fs::path rel = fs::path(file).lexically_relative(out_dir);
    const bool near = !rel.empty() && *rel.begin() != "..";
    image["uri"] = to_uri(near ? rel.string() : fs::absolute(file).string());
    if (!near) {
        const fs::path to = out_dir / fs::path(file).filename();
        std::vector<std::uint8_t> bytes;
        std::string err = read_file(file, &bytes);
        if (!err.empty()) return err;
        err = write_file_atomic(to.string(), bytes);
        if (!err.empty()) return err;
        image["uri"] = to_uri(to.filename().string());
    }
    return {};
}

// Points each image of `stitched` at its new file: appended to *bin when `append` (a GLB copy of
// a GLB with a binary chunk), else by a uri (reference_image_file). Returns "" or an error for an
// image the source does not have, or a file that cannot be read or copied.
std::string point_to_stitched(const std::string& source, const std::map<int, std::string>& stitched,
                              bool append, const fs::path& out_dir, json* doc,
                              std::vector<std::uint8_t>* bin) {
    json& images = (*doc)["images"];
    if (!stitched.empty() && !images.is_array())
        return file_name(source) + ": has no images to replace";
    for (const auto& [index, file] : stitched) {
        if (index < 0 || index >= static_cast<int>(images.size()))
            return file_name(source) + ": has no image " + std::to_string(index);
        json& image = images[static_cast<std::size_t>(index)];
        const std::string err = append ? append_image_to_bin(file, doc, image, bin)
                                       : reference_image_file(file, out_dir, image);
        if (!err.empty()) return err;
    }
    return {};
}

// The buffers of the copy: a GLB source's binary chunk (buffer 0 without a uri) either stays the
// chunk, its byteLength grown to *bin's size when images were appended, or (a .gltf copy) is
// written as OUT.bin, exactly byteLength bytes; every other buffer's file is carried
// (carry_file). Returns "" or a one-line error naming the file.
std::string carry_buffers(const GltfFile& src, const std::string& out, bool to_glb, bool append,
                          const std::vector<std::uint8_t>& bin, CopyFolders* folders, json* doc) {
    json& buffers = (*doc)["buffers"];
    for (std::size_t b = 0; buffers.is_array() && b < buffers.size(); ++b) {
        json& buffer = buffers[b];
        const bool is_bin = src.glb && b == 0 && !buffer.contains("uri");
        if (!is_bin) {
            std::string err = carry_file(buffer, folders);
            if (!err.empty()) return err;
            continue;
        }
        if (append) {
            buffer["byteLength"] = bin.size();
        } else if (!to_glb) {
            // The chunk may be padded past the buffer's length; the file is exactly it.
            const std::string bin_name = fs::path(out).stem().string() + ".bin";
            std::vector<std::uint8_t> exact = bin;
            if (buffer.contains("byteLength") && buffer["byteLength"].is_number_unsigned() &&
                buffer["byteLength"].get<std::uint64_t>() <= exact.size())
                exact.resize(buffer["byteLength"].get<std::size_t>());
            std::string err = write_file_atomic((folders->out_dir / bin_name).string(), exact);
            if (!err.empty()) return err;
            buffer["uri"] = to_uri(bin_name);
        }
    }
    return {};
}

}  // namespace

std::string write_gltf_copy(const std::string& source, const std::string& out,
                            const std::map<int, std::string>& stitched) {
    GltfFile src;
    std::string err = read_gltf(source, &src);
    if (!err.empty()) return err;
    const std::string ext = lower_extension(out);
    if (ext != ".gltf" && ext != ".glb")
        return out + ": the model copy must be named .gltf or .glb";
    if (same_file(source, out)) return out + ": would overwrite the source model";
    const bool to_glb = ext == ".glb";
    json doc = src.doc;
    CopyFolders folders{fs::absolute(source).parent_path(), fs::absolute(out).parent_path(), {}};
    std::error_code ec;
    fs::create_directories(folders.out_dir, ec);

    std::vector<std::uint8_t> bin = src.bin;
    const bool append = to_glb && src.glb && src.has_bin;
    err = point_to_stitched(source, stitched, append, folders.out_dir, &doc, &bin);
    if (!err.empty()) return err;
    json& images = doc["images"];
    for (std::size_t i = 0; images.is_array() && i < images.size(); ++i) {
        if (stitched.count(static_cast<int>(i))) continue;
        if (!(err = carry_file(images[i], &folders)).empty()) return err;
    }
    err = carry_buffers(src, out, to_glb, append, bin, &folders, &doc);
    if (!err.empty()) return err;
    if (doc.contains("images") && doc["images"].is_null()) doc.erase("images");
    if (doc.contains("buffers") && doc["buffers"].is_null()) doc.erase("buffers");

    std::vector<std::uint8_t> bytes;
    if (to_glb) {
        const bool keep_bin = src.glb && src.has_bin;
        bytes = pack_glb(doc, keep_bin ? &bin : nullptr);
    } else {
        const std::string text = doc.dump(2) + "\n";
        bytes.assign(text.begin(), text.end());
    }
    return write_file_atomic(out, bytes);
}

}  // namespace texstitch::io
