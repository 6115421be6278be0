// Internal: the state a Stitcher keeps between calls (Stitcher::Impl), and the steps of
// Stitcher::Impl::stamp. LivePreview, a friend of Stitcher, works on it too (live_preview.cpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "box_projection.h"
#include "face_selection.h"
#include "face_setup.h"
#include "geometry.h"
#include "image_state.h"
#include "occlusion.h"
#include "texstitch/stitch.h"
#include "wrap_projection.h"

namespace texstitch {

struct Stitcher::Impl {
    internal::Geometry geo;
    std::vector<std::string> image_names;
    int threads = 1;
    std::vector<internal::ImageState> states;  // per image, built on first use (state())
    internal::TriangleQuery query;

    // Buffers reused from stitch to stitch: fresh large allocations cost a page fault per 4 KiB.
    internal::DepthMap depth_map;
    std::vector<std::uint8_t> pad_state;
    std::vector<internal::FaceSetup> face_setups;

    // The faces in the last box asked about (plan() then stamp() of the same box select once).
    // Wrap: the wrapped faces (select_wrapped_faces), box space corners wrapped.
    std::vector<internal::SelectedFace> selection;
    Box selection_box;
    Projection selection_projection = Projection::Box;
    bool selection_valid = false;
    const std::vector<internal::SelectedFace>& faces_in_box(const Box& box,
                                                            const internal::BoxFrame& frame,
                                                            Projection projection);

    // Wrap projection: the scene's welded surface, built on first use (once per scene), and the
    // wrap map of the last box asked about (a drag recomputes it once per new box).
    std::unique_ptr<internal::WeldedSurface> welded;
    internal::WrapMap wrap_map;
    Box wrap_box;
    bool wrap_valid = false;
    const internal::WeldedSurface& surface();
    const internal::WrapMap& wrap(const Box& box, const internal::BoxFrame& frame);

    // The state of `image`, its coverage and masks built on first use.
    internal::ImageState& state(int image);

    // Texel rects (per image) a layer may write, its seam padding included. Empty if it hits
    // nothing or is invalid.
    std::vector<ImageRect> plan(const StitchLayer& layer);

    // Stamps one layer. clip: only texels inside the rect of their image are touched (nullptr:
    // everywhere). Marks changed texels in the changed masks; does not pad.
    StitchReport stamp(std::vector<Image>& images, const StitchLayer& layer,
                       const std::vector<ImageRect>* clip);

    // Pads the seams of `image` inside `region` from the changed masks.
    std::size_t pad(Image& image, int index, const Rect& region);

    std::string image_label(int image) const;

    // The steps of stamp(), in their order.

    // The faces a layer stamps, step 3 of the paper.
    struct StampingFaces {
        const std::vector<internal::SelectedFace>* in_box = nullptr;  // all of them: occluders
        std::vector<internal::SelectedFace> selected;  // those with a target-channel texture
        std::vector<int> images;  // images the stamping faces sample, in first-stamped order
        bool facing = true;       // only faces that face the projector stamp
        // The stamping faces (selected, facing if asked) that sample `image`, in selection order.
        std::vector<const internal::SelectedFace*> sampling(const internal::Geometry& geo,
                                                            int channel, int image) const;
    };
    // The faces in the layer's box: fills report's face counts, and its NothingHit warning and
    // status when none has a texture in the target channel (selected empty).
    StampingFaces stamping_faces(const internal::BoxFrame& frame, const StitchLayer& layer,
                                 StitchReport* report);
    // With the layer's occlusion rule on, rasterises every face in the box into depth_map, about
    // as finely as the stamp lands in texels; otherwise leaves depth_map empty.
    void build_depth_map(const internal::BoxFrame& frame, const StampingFaces& faces,
                         const StitchLayer& layer);
    // Checks images[image] against the scene and the layer and describes it for the per-image
    // steps, clipped to `clip` (nullptr: the whole image). False, with report's error and status,
    // when it is not loaded at the declared size or a normal map lacks three channels.
    bool target_image(std::vector<Image>& images, int image, const StitchOptions& options,
                      const std::vector<ImageRect>* clip, internal::TargetImage* target,
                      StitchReport* report) const;
};

}  // namespace texstitch
