// texstitch app: from a project's stitches to the stitch module's layers, shared by the bake
// pipeline and the editor so both stamp exactly the same thing.
//
// A stitch is a detail material (docs/detail-maps.md): its own detail lands in its target
// channel, and each further map in the channel its kind names, all with the stitch's box, mask
// and fades, in the stitch's place in the stack.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "texstitch/io/project.h"
#include "texstitch/stitch.h"

namespace texstitch::app {

// Decoded detail images, and the pyramids prepared from them, each made once.
class DetailCache {
  public:
    struct Source {
        std::string path;  // absolute
        Image image;
        std::string error;  // "" when it decoded
    };
    // The image at an absolute path, decoded on first use (check ->error).
    const Source& image(const std::string& path);
    // The pyramid of the image at `path` prepared `how`, its alpha multiplied by the image at
    // `mask_path` ("" for none). how.mask is ignored. nullptr and *error on failure.
    const DetailPyramid* pyramid(const std::string& path, const DetailPrepare& how,
                                 const std::string& mask_path, std::string* error);
    // Drops the pyramids not asked for since the previous call, once there are more than
    // `keep` of them. Returns true if it dropped any: layers holding their pointers are stale.
    bool trim(std::size_t keep);
    void clear();

  private:
    std::map<std::string, std::unique_ptr<Source>> images_;
    struct Entry {
        std::unique_ptr<DetailPyramid> pyramid;
        std::string error;
        bool used = true;
    };
    std::map<std::string, Entry> pyramids_;
};

// The layers of one map of a stitch: where it lands and how its detail is read.
struct MapLayer {
    int map = -1;       // -1: the stitch's own detail; otherwise an index into stitch.maps
    std::string image;  // absolute path
    StitchOptions options;
};

// The layers of `stitch` in stamping order, for a scene whose material channels are `channels`
// (a height map goes to the height texture if the model has one, and into the normal map as
// relief when the stitch brings no normal map of its own).
std::vector<MapLayer> map_layers(const io::Project& project, const io::ProjectStitch& stitch,
                                 const std::array<bool, kChannelCount>& channels);

// What a map image probably holds, from its file name (the words texture tools put there:
// "normal", "nrm", "height", "bump", "disp", "rough", "metal", "ao", "occlusion", "emissive",
// "albedo", "color", ...), else from its pixels: a grey image is a height map, a bluish one
// whose red and green hover around the middle a normal map, anything else colour.
MapKind guess_map_kind(const std::string& path, const Image& image);

// The material channels some material of `scene` has a texture for.
std::array<bool, kChannelCount> scene_channels(const Scene& scene);

struct CollectedLayers {
    std::vector<StitchLayer> layers;
    std::vector<int> owners;            // per layer: index of its stitch in the project
    std::map<int, std::string> errors;  // per stitch that could not be turned into layers
};

// Every visible stitch's layers in order. A stitch whose box, options or images are bad gets an
// error and no layers; the others are unaffected.
CollectedLayers collect_layers(const io::Project& project, const Scene& scene, DetailCache& cache);

}  // namespace texstitch::app
