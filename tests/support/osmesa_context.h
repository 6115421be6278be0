// An offscreen OpenGL 3.3+ core context on the CPU (Mesa's OSMesa / llvmpipe), made current for
// the lifetime of the object. The engine draws into it through the same code path as the editor.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace texstitch::test {

class OffscreenContext {
  public:
    OffscreenContext(int width, int height);
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;
    bool ok() const { return ok_; }
    const std::string& error() const { return error_; }
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    void* context_ = nullptr;
    std::vector<std::uint8_t> buffer_;
    int width_, height_;
    bool ok_ = false;
    std::string error_;
};

}  // namespace texstitch::test
