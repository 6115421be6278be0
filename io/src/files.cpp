#include "texstitch/io/files.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace texstitch::io {

std::string uri_decode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() &&
            std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out.push_back(static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16)));
            i += 2;
        } else {
            out.push_back(s[i]);
        }
    }
    return out;
}

std::string file_name(const std::string& path) {
    return fs::path(path).filename().string();
}

std::string lower_extension(const std::string& path) {
    std::string e = fs::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

std::string read_file(const std::string& path, std::vector<std::uint8_t>* out,
                      std::uint64_t max_bytes) {
    std::error_code ec;
    if (!fs::exists(path, ec)) return path + ": file not found";
    if (fs::is_directory(path, ec)) return path + ": is a directory, not a file";
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) return path + ": cannot read its size (" + ec.message() + ")";
    if (size > max_bytes)
        return path + ": file is larger than the " + std::to_string(max_bytes >> 20) + " MiB limit";
    std::ifstream in(path, std::ios::binary);
    if (!in) return path + ": cannot open (" + std::strerror(errno) + ")";
    out->resize(static_cast<std::size_t>(size));
    if (size > 0 &&
        !in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size))) {
        return path + ": read failed";
    }
    return {};
}

std::string temp_path_beside(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const fs::path p(path);
    const std::string name = "." + p.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter.fetch_add(1)) + p.extension().string();
    return (p.parent_path() / name).string();
}

std::string write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    const std::string tmp = temp_path_beside(path);
    {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) return path + ": cannot create a file there (" + std::strerror(errno) + ")";
        const bool ok =
            bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
        const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
        std::fclose(f);
        if (!ok || !flushed) {
            std::remove(tmp.c_str());
            return path + ": write failed (disk full?)";
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::remove(tmp.c_str());
        return path + ": cannot move the finished file into place (" + ec.message() + ")";
    }
    return {};
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (!fs::exists(a, ec) || !fs::exists(b, ec)) return false;
    return fs::equivalent(a, b, ec);
}

}  // namespace texstitch::io
