#include "osmesa_context.h"

#include <GL/osmesa.h>

namespace texstitch::test {

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) {
        error_ = "OSMesa could not create a 3.3 core context";
        return;
    }
    buffer_.resize(static_cast<std::size_t>(width) * height * 4);
    if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        OSMesaDestroyContext(ctx);
        error_ = "OSMesa could not make the context current";
        return;
    }
    context_ = ctx;
    ok_ = true;
}

OffscreenContext::~OffscreenContext() {
    if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

}  // namespace texstitch::test
