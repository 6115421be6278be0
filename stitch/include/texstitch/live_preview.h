// texstitch stitch module: incremental re-stitching for the editor's live preview.
//
// LivePreview keeps the untouched source textures and the stitched result. When a layer changes
// (moved, resized, re-optioned, added, removed, reordered), only the texels that its old and its
// new placement touch (plus their seam padding) are restored from the sources and re-stitched,
// with every layer that overlaps them, in stack order. The result is byte-identical to a full
// Stitcher::apply of the same layers on the sources.
#pragma once

#include <utility>
#include <vector>

#include "texstitch/stitch.h"

namespace texstitch {

class LivePreview {
  public:
    // `stitcher` must outlive the preview. `sources` are the model's textures, untouched.
    LivePreview(Stitcher& stitcher, std::vector<Image> sources);

    // Brings images() up to date with `layers`. Each call compares the layers with the ones of
    // the previous call (by detail pointer, box and options), so pass the whole stack every time.
    // `dirty` (optional) receives the rects of each image that changed, for texture upload.
    // Returns the report of the latest full application of each layer.
    const StackReport& update(const std::vector<StitchLayer>& layers,
                              std::vector<ImageRect>* dirty = nullptr);

    // Forgets the previous layers and restores the sources: the next update() stitches every
    // layer afresh. For when the details previous layers pointed at were freed.
    void reset();

    const std::vector<Image>& images() const { return images_; }
    const std::vector<Image>& sources() const { return sources_; }

  private:
    struct Footprint {
        StitchLayer layer;
        std::vector<ImageRect> rects;  // per image: stamped texels grown by padding
    };
    Stitcher& stitcher_;
    std::vector<Image> sources_;
    std::vector<Image> images_;
    std::vector<Footprint> previous_;
    StackReport report_;
    bool first_ = true;
};

}  // namespace texstitch
