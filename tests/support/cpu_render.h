// A small CPU rasteriser for end-to-end checks: renders a scene's textures, unlit, through an
// orthographic view (typically the projector itself), so a test can compare what a viewer sees
// with the detail that was stamped.
#pragma once

#include <vector>

#include "texstitch/stitch.h"

namespace texstitch::test {

struct OrthoView {
    Box frame;  // view centre, orientation and extent: looks along the frame's -Z like a projector
    int width = 256, height = 256;
};

struct Render {
    Image colour;               // RGBA8, as stored in the textures (no lighting)
    std::vector<float> depth;   // view z of the nearest surface, -inf where nothing was hit
    std::vector<int> triangle;  // flat triangle index, -1 where nothing was hit
    std::vector<float> facing;  // dot of the surface's geometric normal with the view's +Z
};

// images[i] must be decoded for every image the channel uses (RGB or RGBA, 8-bit). Bilinear
// sampling with the binding's wrap modes, like a GPU without mipmaps.
Render render_ortho(const Scene& scene, const std::vector<Image>& images, Channel channel,
                    const OrthoView& view);

// PSNR in dB between two RGBA8 images over pixels where mask is true (RGB only).
double psnr(const Image& a, const Image& b, const std::vector<bool>& mask);

}  // namespace texstitch::test
