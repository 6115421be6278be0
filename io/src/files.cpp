#include "texstitch/io/files.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <thread>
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

bool is_temp_name_for(const std::string& path, const std::string& name) {
    const fs::path p(path);
    const std::string head = "." + p.stem().string() + ".tmp-";
    const std::string tail = p.extension().string();
    if (name.size() < head.size() + 3 + tail.size() || name.compare(0, head.size(), head) != 0 ||
        name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
        return false;
    // Between them: DIGITS "-" DIGITS, nothing else.
    const std::string mid = name.substr(head.size(), name.size() - head.size() - tail.size());
    const std::size_t dash = mid.find('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 == mid.size()) return false;
    for (std::size_t i = 0; i < mid.size(); ++i) {
        if (i == dash) continue;
        if (!std::isdigit(static_cast<unsigned char>(mid[i]))) return false;
    }
    return true;
}

int remove_stale_temps(const std::string& path, double min_age_seconds) {
    const fs::path p(path);
    const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    std::error_code ec;
    int removed = 0;
    const auto now = fs::file_time_type::clock::now();
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!is_temp_name_for(path, name)) continue;
        std::error_code e2;
        if (!it->is_regular_file(e2) || e2) continue;
        const auto when = fs::last_write_time(it->path(), e2);
        if (e2) continue;
        const double age = std::chrono::duration<double>(now - when).count();
        if (age > min_age_seconds && fs::remove(it->path(), e2)) ++removed;
    }
    return removed;
}

namespace {

std::mutex& fault_mutex() {
    static std::mutex m;
    return m;
}
WriteFault g_fault;
bool g_fault_loaded = false;  // the environment variable read
int g_fault_writes = 0;       // writes seen since the fault was set
int g_faults_fired = 0;

// The fault for this write (Kind::none when it is not the one to fault) and the slowness.
WriteFault take_fault() {
    std::lock_guard<std::mutex> lock(fault_mutex());
    if (!g_fault_loaded) {
        g_fault_loaded = true;
        if (const char* env = std::getenv("TEXSTITCH_TEST_WRITE_FAULT")) {
            WriteFault f;
            if (parse_write_fault(env, &f).empty()) g_fault = f;
        }
    }
    WriteFault f = g_fault;
    const int n = g_fault_writes++;
    if (f.kind != WriteFault::Kind::none && n == f.skip) {
        ++g_faults_fired;
    } else {
        f.kind = WriteFault::Kind::none;
    }
    return f;
}

[[noreturn]] void die_now() {
    ::raise(SIGKILL);
    std::_Exit(137);
}

std::string sys_error() {
    return std::strerror(errno);
}

}  // namespace

void set_write_fault(const WriteFault& fault) {
    std::lock_guard<std::mutex> lock(fault_mutex());
    g_fault = fault;
    g_fault_loaded = true;
    g_fault_writes = 0;
    g_faults_fired = 0;
}

int write_faults_fired() {
    std::lock_guard<std::mutex> lock(fault_mutex());
    return g_faults_fired;
}

std::string parse_write_fault(const std::string& spec, WriteFault* out) {
    WriteFault f;
    std::size_t at = 0;
    bool first = true;
    while (at <= spec.size()) {
        const std::size_t comma = std::min(spec.find(',', at), spec.size());
        const std::string part = spec.substr(at, comma - at);
        const std::size_t colon = part.find(':');
        const std::string key = part.substr(0, colon);
        const std::string value = colon == std::string::npos ? "" : part.substr(colon + 1);
        std::uint64_t number = 0;
        if (!value.empty()) {
            if (value.find_first_not_of("0123456789") != std::string::npos || value.size() > 18)
                return "'" + part + "': not a whole number";
            number = std::stoull(value);
        }
        using K = WriteFault::Kind;
        static const std::pair<const char*, K> kinds[] = {
            {"none", K::none},
            {"fail-after", K::fail_after_bytes},
            {"abort-after", K::abort_after_bytes},
            {"fail-before-fsync", K::fail_before_fsync},
            {"abort-before-fsync", K::abort_before_fsync},
            {"fail-before-rename", K::fail_before_rename},
            {"abort-before-rename", K::abort_before_rename},
        };
        bool known = false;
        if (first) {
            for (const auto& [name, kind] : kinds) {
                if (key != name) continue;
                const bool takes_bytes = kind == K::fail_after_bytes || kind == K::abort_after_bytes;
                if (takes_bytes == value.empty()) return "'" + part + "': wrong use of a byte count";
                f.kind = kind;
                f.bytes = number;
                known = true;
            }
        } else if (key == "skip" && !value.empty()) {
            f.skip = static_cast<int>(std::min<std::uint64_t>(number, 1u << 30));
            known = true;
        } else if (key == "slow" && !value.empty()) {
            f.slow_ms = static_cast<int>(std::min<std::uint64_t>(number, 60000));
            known = true;
        }
        if (!known) return "'" + part + "': not a write fault";
        first = false;
        at = comma + 1;
    }
    *out = f;
    return {};
}

std::string write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    using K = WriteFault::Kind;
    const WriteFault fault = take_fault();
    remove_stale_temps(path, kStaleTempAge);
    const std::string tmp = temp_path_beside(path);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) return path + ": cannot create a file there (" + sys_error() + ")";
    const auto give_up = [&](const std::string& why) {
        ::close(fd);
        ::unlink(tmp.c_str());
        return path + ": " + why;
    };
    constexpr std::size_t kChunk = 64 * 1024;
    std::size_t done = 0;
    while (done < bytes.size()) {
        std::size_t n = std::min(kChunk, bytes.size() - done);
        const bool at_fault = (fault.kind == K::fail_after_bytes ||
                               fault.kind == K::abort_after_bytes) &&
                              done + n >= fault.bytes;
        if (at_fault) n = static_cast<std::size_t>(std::max<std::uint64_t>(fault.bytes, done) - done);
        const ssize_t w = n == 0 ? 0 : ::write(fd, bytes.data() + done, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return give_up("write failed (" + sys_error() + ")");
        }
        done += static_cast<std::size_t>(w);
        if (at_fault && done >= fault.bytes) {
            if (fault.kind == K::abort_after_bytes) die_now();
            return give_up("write failed (injected fault after " + std::to_string(done) +
                           " bytes)");
        }
        if (fault.slow_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(fault.slow_ms));
    }
    if (fault.kind == K::fail_after_bytes || fault.kind == K::abort_after_bytes) {
        // Asked to fault past the end: the write is complete, fault now (before the sync).
        if (fault.kind == K::abort_after_bytes) die_now();
        return give_up("write failed (injected fault after " + std::to_string(done) + " bytes)");
    }
    if (fault.kind == K::abort_before_fsync) die_now();
    if (fault.kind == K::fail_before_fsync) return give_up("cannot flush to disk (injected fault)");
    if (::fsync(fd) != 0) return give_up("cannot flush to disk (" + sys_error() + ")");
    if (::close(fd) != 0) {
        ::unlink(tmp.c_str());
        return path + ": write failed (" + sys_error() + ")";
    }
    if (fault.kind == K::abort_before_rename) die_now();
    if (fault.kind == K::fail_before_rename) {
        ::unlink(tmp.c_str());
        return path + ": cannot move the finished file into place (injected fault)";
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = sys_error();
        ::unlink(tmp.c_str());
        return path + ": cannot move the finished file into place (" + why + ")";
    }
    // The rename itself reaches the disk with the folder.
    const fs::path parent = fs::path(path).parent_path();
    const int dfd = ::open(parent.empty() ? "." : parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
    return {};
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (!fs::exists(a, ec) || !fs::exists(b, ec)) return false;
    return fs::equivalent(a, b, ec);
}

}  // namespace texstitch::io
