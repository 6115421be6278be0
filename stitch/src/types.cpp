#include "texstitch/types.h"

#include <cmath>
#include <cstring>

#include "texstitch/stitch.h"

namespace texstitch {

int bytes_per_channel(PixelType type) {
    switch (type) {
        case PixelType::U8:
            return 1;
        case PixelType::U16:
            return 2;
        case PixelType::F32:
            return 4;
    }
    return 1;
}

std::size_t pixel_bytes(const Image& image) {
    return static_cast<std::size_t>(image.channels) *
           static_cast<std::size_t>(bytes_per_channel(image.type));
}

std::string validate_image(const Image& image) {
    if (image.width <= 0 || image.height <= 0) return "image has no pixels";
    if (image.channels < 1 || image.channels > 4) {
        return "image has " + std::to_string(image.channels) + " channels (1 to 4 are supported)";
    }
    const std::size_t expected = static_cast<std::size_t>(image.width) *
                                 static_cast<std::size_t>(image.height) * pixel_bytes(image);
    if (image.pixels.size() != expected) return "image pixel buffer does not match its size";
    return {};
}

namespace {
constexpr const char* kChannelNames[kChannelCount] = {"baseColor", "normal",   "metallicRoughness",
                                                      "occlusion", "emissive", "height"};
constexpr const char* kBlendNames[kBlendModeCount] = {"over", "multiply", "screen", "overlay",
                                                      "add",  "max",      "min"};
constexpr const char* kMapKindNames[kMapKindCount] = {
    "auto",     "baseColor",         "normal",    "height",  "roughness",
    "metallic", "metallicRoughness", "occlusion", "emissive"};
}  // namespace

const char* map_kind_name(MapKind kind) {
    return kMapKindNames[static_cast<int>(kind)];
}

bool parse_map_kind(const std::string& name, MapKind* out) {
    for (int i = 0; i < kMapKindCount; ++i) {
        if (name == kMapKindNames[i]) {
            *out = static_cast<MapKind>(i);
            return true;
        }
    }
    if (name == "color" || name == "colour") {
        *out = MapKind::Color;
        return true;
    }
    return false;
}

MapKind resolve_map_kind(MapKind kind, Channel target) {
    if (kind != MapKind::Auto) return kind;
    switch (target) {
        case Channel::BaseColor:
            return MapKind::Color;
        case Channel::Normal:
            return MapKind::Normal;
        case Channel::MetallicRoughness:
            return MapKind::MetallicRoughness;
        case Channel::Occlusion:
            return MapKind::Occlusion;
        case Channel::Emissive:
            return MapKind::Emissive;
        case Channel::Height:
            return MapKind::Height;
    }
    return MapKind::Color;
}

bool map_fits_channel(MapKind kind, Channel target) {
    switch (resolve_map_kind(kind, target)) {
        case MapKind::Auto:
            return true;
        case MapKind::Color:
        case MapKind::Emissive:
            return is_colour_channel(target);
        case MapKind::Normal:
            return target == Channel::Normal;
        case MapKind::Height:
            return target == Channel::Height || target == Channel::Normal;
        case MapKind::Roughness:
        case MapKind::Metallic:
        case MapKind::MetallicRoughness:
            return target == Channel::MetallicRoughness;
        case MapKind::Occlusion:
            return target == Channel::Occlusion;
    }
    return false;
}

Channel default_channel(MapKind kind) {
    switch (kind) {
        case MapKind::Auto:
        case MapKind::Color:
            return Channel::BaseColor;
        case MapKind::Normal:
            return Channel::Normal;
        case MapKind::Height:
            return Channel::Height;
        case MapKind::Roughness:
        case MapKind::Metallic:
        case MapKind::MetallicRoughness:
            return Channel::MetallicRoughness;
        case MapKind::Occlusion:
            return Channel::Occlusion;
        case MapKind::Emissive:
            return Channel::Emissive;
    }
    return Channel::BaseColor;
}

bool operator==(const StitchOptions& a, const StitchOptions& b) {
    return a.target == b.target && a.opacity == b.opacity && a.blend == b.blend &&
           a.facing == b.facing && a.occlusion == b.occlusion &&
           a.angle_fade_start == b.angle_fade_start && a.angle_fade_end == b.angle_fade_end &&
           a.depth_fade == b.depth_fade && a.padding == b.padding && a.source == b.source &&
           a.normal_directx == b.normal_directx && a.bump_strength == b.bump_strength &&
           a.projection == b.projection;
}

const char* projection_name(Projection projection) {
    return projection == Projection::Wrap ? "wrap" : "box";
}

bool parse_projection(const std::string& name, Projection* out) {
    if (name == "box" || name == "wrap") {
        *out = name == "wrap" ? Projection::Wrap : Projection::Box;
        return true;
    }
    return false;
}

const char* channel_name(Channel channel) {
    return kChannelNames[static_cast<int>(channel)];
}

bool parse_channel(const std::string& name, Channel* out) {
    for (int i = 0; i < kChannelCount; ++i) {
        if (name == kChannelNames[i]) {
            *out = static_cast<Channel>(i);
            return true;
        }
    }
    return false;
}

bool is_colour_channel(Channel channel) {
    return channel == Channel::BaseColor || channel == Channel::Emissive;
}

const char* blend_mode_name(BlendMode mode) {
    return kBlendNames[static_cast<int>(mode)];
}

bool parse_blend_mode(const std::string& name, BlendMode* out) {
    for (int i = 0; i < kBlendModeCount; ++i) {
        if (name == kBlendNames[i]) {
            *out = static_cast<BlendMode>(i);
            return true;
        }
    }
    if (name == "replace") {
        *out = BlendMode::Over;
        return true;
    }
    return false;
}

const char* warning_kind_name(WarningKind kind) {
    switch (kind) {
        case WarningKind::NothingHit:
            return "nothing-hit";
        case WarningKind::SharedTexels:
            return "shared-texels";
        case WarningKind::LowTexelDensity:
            return "low-texel-density";
        case WarningKind::NothingStamped:
            return "nothing-stamped";
        case WarningKind::WrapFolded:
            return "wrap-folded";
        case WarningKind::WrapDisconnected:
            return "wrap-disconnected";
    }
    return "unknown";
}

Rect rect_union(const Rect& a, const Rect& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

Rect rect_intersection(const Rect& a, const Rect& b) {
    Rect r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
    if (r.empty()) return {};
    return r;
}

Rect rect_grow(const Rect& r, int by, int width, int height) {
    if (r.empty()) return r;
    if (by < 0) return {0, 0, width, height};
    return {std::max(0, r.x0 - by), std::max(0, r.y0 - by), std::min(width, r.x1 + by),
            std::min(height, r.y1 + by)};
}

void add_image_rect(std::vector<ImageRect>& list, int image, const Rect& r) {
    if (r.empty()) return;
    for (auto& [i, rect] : list) {
        if (i == image) {
            rect = rect_union(rect, r);
            return;
        }
    }
    list.push_back(ImageRect{image, r});
}

void merge_image_rect(std::vector<ImageRect>& list, int image, Rect r) {
    if (r.empty()) return;
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (list[i].image != image || rect_intersection(list[i].texels, r).empty()) continue;
            r = rect_union(r, list[i].texels);
            list.erase(list.begin() + static_cast<std::ptrdiff_t>(i));
            merged = true;
            break;
        }
    }
    list.push_back(ImageRect{image, r});
}

Rect grow_by_padding(const Rect& r, int padding, ImageSize size) {
    if (r.empty()) return r;
    if (padding < 0) return Rect{0, 0, size.width, size.height};
    return rect_grow(r, padding, size.width, size.height);
}

std::string validate_layer(const Box& box, const StitchOptions& o) {
    const float values[] = {box.center.x,   box.center.y,   box.center.z,   box.rotation.x,
                            box.rotation.y, box.rotation.z, box.rotation.w, box.size.x,
                            box.size.y,     box.size.z};
    const char* names[] = {"center",   "center",   "center", "rotation", "rotation",
                           "rotation", "rotation", "size",   "size",     "size"};
    for (int i = 0; i < 10; ++i) {
        if (!std::isfinite(values[i]))
            return std::string("'") + names[i] + "' is not a finite number";
    }
    if (!(box.size.x > 0.0f && box.size.y > 0.0f && box.size.z > 0.0f)) {
        return "'size' must be positive along all three axes";
    }
    const float len =
        glm::length(glm::vec4(box.rotation.x, box.rotation.y, box.rotation.z, box.rotation.w));
    if (std::fabs(len - 1.0f) > 1e-3f) return "'rotation' is not a unit quaternion";
    if (!(o.opacity >= 0.0f && o.opacity <= 1.0f)) return "'opacity' must lie in [0, 1]";
    if (!(o.angle_fade_start >= 0.0f && o.angle_fade_start <= 180.0f) ||
        !(o.angle_fade_end >= 0.0f && o.angle_fade_end <= 180.0f)) {
        return "'angleFade' angles must lie in [0, 180] degrees";
    }
    if (!(o.depth_fade >= 0.0f && o.depth_fade <= 1.0f)) return "'depthFade' must lie in [0, 1]";
    if (o.padding < kPaddingFill) return "'padding' must be a texel count >= 0, or \"fill\"";
    if (!map_fits_channel(o.source, o.target)) {
        return std::string("a ") + map_kind_name(o.source) + " detail cannot be stamped into the " +
               channel_name(o.target) + " channel";
    }
    if (!(std::isfinite(o.bump_strength) && o.bump_strength >= 0.0f && o.bump_strength <= 1000.0f))
        return "'strength' must lie in [0, 1000]";
    if (o.projection != Projection::Box && o.projection != Projection::Wrap)
        return "'projection' must be \"box\" or \"wrap\"";
    return {};
}

}  // namespace texstitch
