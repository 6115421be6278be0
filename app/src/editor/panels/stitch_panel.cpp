#include <imgui.h>
#include <imgui_internal.h>  // ImGui::GetItemID: one undo step per widget gesture
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include "editor/panels/common.h"

namespace texstitch::editor {

namespace {

// The edits this frame made to the stitch, and the gesture they are part of.
struct Edits {
    bool changed = false;
    Gesture gesture = Gesture::None;
    // After a widget: when it changed its value, the edit is part of that widget's gesture.
    void widget(bool changed_value) {
        if (!changed_value) return;
        changed = true;
        gesture = widget_gesture(ImGui::GetItemID());
    }
    // An edit that is an undo step of its own.
    void step() {
        changed = true;
        gesture = Gesture::None;
    }
};

// Euler angles in degrees (glm's X, Y, Z order) for a rotation, choosing of the two equivalent
// triples the one with the smaller X and Z turns, so that a box turned about Y reads (0, 180, 0)
// rather than (180, 0, 180).
glm::vec3 readable_euler(const glm::quat& q) {
    const glm::vec3 a = glm::degrees(glm::eulerAngles(glm::normalize(q)));
    auto wrap = [](float d) {
        while (d > 180.0f) d -= 360.0f;
        while (d <= -180.0f) d += 360.0f;
        return std::abs(d) < 5e-4f ? 0.0f : d;
    };
    const glm::vec3 b(wrap(a.x + 180.0f), wrap(180.0f - a.y), wrap(a.z + 180.0f));
    const glm::vec3 aw(wrap(a.x), wrap(a.y), wrap(a.z));
    return std::abs(b.x) + std::abs(b.z) + 1e-3f < std::abs(aw.x) + std::abs(aw.z) ? b : aw;
}

// The names of the blend modes and map kinds, for combos.
struct Names {
    const char* blends[kBlendModeCount];
    const char* kinds[kMapKindCount];  // [0] is Auto, which only the stitch's own detail may be
    const char* channels[kChannelCount];
    Names() {
        for (int b = 0; b < kBlendModeCount; ++b)
            blends[b] = blend_mode_name(static_cast<BlendMode>(b));
        for (int k = 0; k < kMapKindCount; ++k) kinds[k] = map_kind_name(static_cast<MapKind>(k));
        for (int c = 0; c < kChannelCount; ++c) channels[c] = channel_name(static_cast<Channel>(c));
    }
};

// A height map's relief strength when it goes into a normal map; a normal map's convention.
void strength_and_convention(MapKind kind, Channel target, float* strength, bool* directx,
                             Edits& edits) {
    if (kind == MapKind::Height && target == Channel::Normal) {
        edits.widget(ImGui::SliderFloat("Strength", strength, 0.0f, 20.0f, "%.2f %%",
                                        ImGuiSliderFlags_Logarithmic));
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Relief height of white over black, in percent of the box width");
    }
    if (kind == MapKind::Normal) {
        int c = *directx ? 1 : 0;
        const char* conventions[] = {"OpenGL (+Y up)", "DirectX (+Y down)"};
        if (ImGui::Combo("Convention", &c, conventions, 2)) {
            *directx = c == 1;
            edits.widget(true);
        }
    }
}

// The stitch's own detail, what it holds and where it goes.
void own_detail(io::ProjectStitch& s, const Document& doc, const Names& names, Edits& edits) {
    ImGui::TextWrapped("%s", s.detail.c_str());
    const LoadedDetail& d = doc.detail_of(s);
    if (!d.error.empty()) ImGui::TextColored(kErrorText, "%s", d.error.c_str());
    int kind = static_cast<int>(s.options.source);
    if (ImGui::Combo("Holds", &kind, names.kinds, kMapKindCount)) {
        s.options.source = static_cast<MapKind>(kind);
        if (!map_fits_channel(s.options.source, s.options.target))
            s.options.target = default_channel(s.options.source);
        edits.widget(true);
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("What the detail image holds; auto: what its target channel holds");
    int target = static_cast<int>(s.options.target);
    if (ImGui::Combo("Target", &target, names.channels, kChannelCount)) {
        s.options.target = static_cast<Channel>(target);
        if (!map_fits_channel(s.options.source, s.options.target)) s.options.source = MapKind::Auto;
        edits.widget(true);
    }
    strength_and_convention(resolve_map_kind(s.options.source, s.options.target), s.options.target,
                            &s.options.bump_strength, &s.options.normal_directx, edits);
}

// One further map: its kind, image, opacity, blend and strength or convention. Returns true when
// its remove button was clicked.
bool further_map(io::ProjectMap& map, const Document& doc, const Names& names, Edits& edits) {
    bool remove = false;
    ImGui::Separator();
    int k = static_cast<int>(map.kind) - 1;
    if (ImGui::Combo("Map", &k, names.kinds + 1, kMapKindCount - 1)) {
        map.kind = static_cast<MapKind>(k + 1);
        edits.widget(true);
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Remove this map from the stitch");
    ImGui::TextWrapped("%s", map.image.c_str());
    const LoadedDetail& md = doc.image_of(map.image);
    if (!md.error.empty()) ImGui::TextColored(kErrorText, "%s", md.error.c_str());
    edits.widget(ImGui::SliderFloat("Opacity", &map.opacity, 0.0f, 1.0f, "%.2f"));
    if (map.kind != MapKind::Normal) {
        int b = static_cast<int>(map.blend);
        if (ImGui::Combo("Blend", &b, names.blends, kBlendModeCount)) {
            map.blend = static_cast<BlendMode>(b);
            edits.widget(true);
        }
    }
    strength_and_convention(
        map.kind, map.kind == MapKind::Height ? Channel::Normal : default_channel(map.kind),
        &map.strength, &map.directx, edits);
    return remove;
}

void maps_section(io::ProjectStitch& s, const Document& doc, const Names& names, Edits& edits,
                  Command* command) {
    own_detail(s, doc, names, edits);
    int remove = -1;
    for (std::size_t m = 0; m < s.maps.size(); ++m) {
        ImGui::PushID(static_cast<int>(m));
        if (further_map(s.maps[m], doc, names, edits)) remove = static_cast<int>(m);
        ImGui::PopID();
    }
    if (remove >= 0) {
        s.maps.erase(s.maps.begin() + remove);
        edits.step();
    }
    ImGui::Separator();
    if (ImGui::Button("Add map...")) *command = Command::AddMap;
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "Another map of the same stitch (normal, roughness, ...): same box, mask and "
            "fades");
    ImGui::SameLine();
    if (ImGui::Button("Mask...")) *command = Command::ChooseMask;
    if (!s.mask.empty()) {
        ImGui::SameLine();
        if (ImGui::SmallButton("No mask")) {
            s.mask.clear();
            edits.step();
        }
        ImGui::TextDisabled("Mask");
        ImGui::SameLine(0, 6);
        ImGui::TextWrapped("%s", s.mask.c_str());
    }
}

void options_section(StitchOptions& o, const Names& names, Edits& edits) {
    edits.widget(ImGui::SliderFloat("Opacity", &o.opacity, 0.0f, 1.0f, "%.2f"));
    int blend = static_cast<int>(o.blend);
    if (ImGui::Combo("Blend", &blend, names.blends, kBlendModeCount)) {
        o.blend = static_cast<BlendMode>(blend);
        edits.widget(true);
    }
    int projection = static_cast<int>(o.projection);
    const char* projections[] = {"Box", "Wrap"};
    if (ImGui::Combo("Projection", &projection, projections, kProjectionCount)) {
        o.projection = static_cast<Projection>(projection);
        edits.widget(true);
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "Box: straight along the box's -Z. Wrap: follows the surface like a sticker from "
            "where the box's centre aims (facing and occlusion do not apply)");
    if (o.projection == Projection::Wrap) ImGui::BeginDisabled();
    edits.widget(ImGui::Checkbox("Facing only", &o.facing));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Stamp only faces turned towards the front face");
    ImGui::SameLine();
    edits.widget(ImGui::Checkbox("Occlusion", &o.occlusion));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Stamp only the first surface along the projection");
    if (o.projection == Projection::Wrap) ImGui::EndDisabled();
    edits.widget(ImGui::SliderFloat("Fade from", &o.angle_fade_start, 0.0f, 180.0f, "%.0f deg"));
    edits.widget(ImGui::SliderFloat("Fade to", &o.angle_fade_end, 0.0f, 180.0f, "%.0f deg"));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "Angle fade between the surface and the projection; off when "
            "'from' >= 'to'");
    edits.widget(ImGui::SliderFloat("Depth fade", &o.depth_fade, 0.0f, 1.0f, "%.2f"));
    bool fill = o.padding == kPaddingFill;
    int padding = fill ? 16 : o.padding;
    if (fill) ImGui::BeginDisabled();
    if (ImGui::SliderInt("Padding", &padding, 0, 64, "%d texels")) {
        o.padding = padding;
        edits.widget(true);
    }
    if (fill) ImGui::EndDisabled();
    if (ImGui::Checkbox("Fill the gutter", &fill)) {
        o.padding = fill ? kPaddingFill : 16;
        edits.widget(true);
    }
}

void box_section(io::ProjectStitch& s, StitchPanelState& ui, Edits& edits) {
    const float speed = std::max(glm::length(ui.model_extent), 1e-3f) * 0.002f;
    edits.widget(ImGui::DragFloat3("Centre", &s.box.center.x, speed, 0.0f, 0.0f, "%.4g"));
    if (ui.euler_of != s.box.rotation) {
        ui.euler = readable_euler(s.box.rotation);
        ui.euler_of = s.box.rotation;
    }
    glm::vec3 euler = ui.euler;
    if (ImGui::DragFloat3("Rotation", &euler.x, 0.5f, 0.0f, 0.0f, "%.1f deg")) {
        ui.euler = euler;
        s.box.rotation = glm::normalize(glm::quat(glm::radians(euler)));
        ui.euler_of = s.box.rotation;
        edits.widget(true);
    }
    bool& keep = ui.keep_aspect.try_emplace(s.name, true).first->second;
    glm::vec3 size = s.box.size;
    if (ImGui::DragFloat3("Size", &size.x, speed, 1e-6f, 1e6f, "%.4g")) {
        if (keep && size.x != s.box.size.x && s.box.size.x > 0.0f) {
            size.y = s.box.size.y * size.x / s.box.size.x;
        } else if (keep && size.y != s.box.size.y && s.box.size.y > 0.0f) {
            size.x = s.box.size.x * size.y / s.box.size.y;
        }
        s.box.size = size;
        edits.widget(true);
    }
    ImGui::Checkbox("Keep aspect", &keep);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Width and height change together");
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped(
        "Drag on the model to place the box; W, E, R switch the handles; C "
        "makes it follow the camera.");
    ImGui::PopStyleColor();
}

// What the last exact stitch did with stitch `index`.
void result_section(int index, const Document& doc) {
    const auto err = doc.stitch_errors().find(index);
    if (err != doc.stitch_errors().end()) {
        ImGui::TextColored(kErrorText, "Not applied: %s", err->second.c_str());
    } else if (const StitchReport* r = doc.report_of(index)) {
        ImGui::Text("%s faces in the box, %s facing", with_commas(r->faces_selected).c_str(),
                    with_commas(r->faces_facing).c_str());
        ImGui::Text("%s texels written", with_commas(r->texels_written).c_str());
    } else {
        ImGui::TextDisabled("Hidden: not stitched.");
    }
}

}  // namespace

bool keeps_aspect(const StitchPanelState& ui, const std::string& stitch_name) {
    const auto it = ui.keep_aspect.find(stitch_name);
    return it == ui.keep_aspect.end() || it->second;
}

bool stitch_panel(const PanelRect& where, io::ProjectStitch* stitch, int index, const Document& doc,
                  StitchPanelState& ui, Gesture* gesture, Command* command) {
    *command = Command::None;
    *gesture = Gesture::None;
    place(where);
    ImGui::Begin("Stitch", nullptr, kPanelFlags);
    if (!stitch) {
        ImGui::TextDisabled("Select a stitch in Layers.");
        ImGui::End();
        return false;
    }
    io::ProjectStitch& s = *stitch;
    const Names names;
    Edits edits;
    ImGui::PushItemWidth(-90.0f);
    edits.widget(ImGui::InputText("Name", &s.name));
    if (ImGui::CollapsingHeader("Maps", ImGuiTreeNodeFlags_DefaultOpen))
        maps_section(s, doc, names, edits, command);
    if (ImGui::CollapsingHeader("Stitch", ImGuiTreeNodeFlags_DefaultOpen))
        options_section(s.options, names, edits);
    if (ImGui::CollapsingHeader("Box", ImGuiTreeNodeFlags_DefaultOpen)) box_section(s, ui, edits);
    ImGui::PopItemWidth();
    if (ImGui::CollapsingHeader("Result", ImGuiTreeNodeFlags_DefaultOpen))
        result_section(index, doc);
    ImGui::End();
    *gesture = edits.gesture;
    return edits.changed;
}

}  // namespace texstitch::editor
