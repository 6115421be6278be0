#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "editor/panels/common.h"

namespace texstitch::editor {

namespace {

// The texture the selected stitch shows best: the first it wrote into, else the first texture of
// its target channel, else the model's first texture. -1 when the model has none.
int followed_image(const Document& doc, int selected) {
    if (const StitchReport* r = doc.report_of(selected)) {
        for (const ImageReport& ir : r->images)
            if (ir.texels_written > 0) return ir.image;
    }
    if (selected >= 0) {
        const Channel c = doc.project().stitches[static_cast<std::size_t>(selected)].options.target;
        for (const Material& m : doc.scene().materials)
            if (m.channels[static_cast<int>(c)].image >= 0)
                return m.channels[static_cast<int>(c)].image;
    }
    const io::Model& model = doc.model();
    for (std::size_t i = 0; i < model.images.size(); ++i)
        if (model.images[i].used) return static_cast<int>(i);
    return -1;
}

// The image list, the wireframe switch and Fit. Returns true when one of them changed ui.
bool toolbar(const Document& doc, TextureViewState& ui) {
    bool changed = false;
    const io::Model& model = doc.model();
    const std::string current = ui.image >= 0 && ui.image < static_cast<int>(model.images.size())
                                    ? model.images[static_cast<std::size_t>(ui.image)].name
                                    : std::string("(none)");
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Wireframe  Fit").x - 60.0f);
    if (ImGui::BeginCombo("##image", current.c_str())) {
        if (ImGui::Selectable("Follow the selected stitch", ui.follow)) {
            ui.follow = true;
            changed = true;
        }
        for (std::size_t i = 0; i < model.images.size(); ++i) {
            if (!model.images[i].used) continue;
            const ImageSize sz = doc.scene().image_sizes[i];
            // A UDIM tile is its own image: the list picks the tile.
            const std::string tile = model.images[i].udim_tile > 0
                                         ? "  tile " + std::to_string(model.images[i].udim_tile)
                                         : "";
            const std::string label = model.images[i].name + tile + "  (" +
                                      std::to_string(sz.width) + " x " +
                                      std::to_string(sz.height) + ")";
            if (ImGui::Selectable(label.c_str(), static_cast<int>(i) == ui.image)) {
                ui.image = static_cast<int>(i);
                ui.follow = false;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    changed |= ImGui::Checkbox("Wireframe", &ui.wireframe);
    ImGui::SameLine();
    if (ImGui::SmallButton("Fit")) {
        ui.zoom = 1.0f;
        ui.centre = glm::vec2(0.5f);
        changed = true;
    }
    return changed;
}

}  // namespace

bool texture_panel(const PanelRect& where, const Document& doc, int selected, unsigned texture_name,
                   TextureViewState& ui, TextureView* wanted) {
    place(where);
    ImGui::Begin("Texture", nullptr, kPanelFlags);
    *wanted = TextureView{};
    if (!doc.loaded()) {
        ImGui::End();
        return false;
    }
    bool changed = false;
    // Follow the selected stitch's target texture unless the artist picked one.
    if (ui.follow || ui.image < 0) {
        const int image = followed_image(doc, selected);
        if (image != ui.image && image >= 0) ui.image = image;
    }
    changed |= toolbar(doc, ui);
    const ImVec2 size = ImGui::GetContentRegionAvail();
    const float fb = ImGui::GetIO().DisplayFramebufferScale.x;
    if (size.x > 4 && size.y > 4) {
        const float aspect = size.x / std::max(size.y - 2.0f, 1.0f);
        const glm::vec2 extent(0.5f / ui.zoom * std::max(aspect, 1.0f),
                               0.5f / ui.zoom * std::max(1.0f / aspect, 1.0f));
        wanted->image = ui.image;
        wanted->uv_min = ui.centre - extent;
        wanted->uv_max = ui.centre + extent;
        wanted->width = std::max(1, static_cast<int>(size.x * fb));
        wanted->height = std::max(1, static_cast<int>((size.y - 2.0f) * fb));
        wanted->wireframe = ui.wireframe;
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_name)),
                     ImVec2(size.x, size.y - 2.0f));
        if (ImGui::IsItemHovered()) {
            ImGuiIO& io = ImGui::GetIO();
            const glm::vec2 rel((io.MousePos.x - origin.x) / size.x,
                                (io.MousePos.y - origin.y) / (size.y - 2.0f));
            const glm::vec2 uv = ui.centre - extent + 2.0f * extent * rel;
            if (io.MouseWheel != 0.0f) {
                const float f = std::pow(1.25f, io.MouseWheel);
                ui.zoom = std::clamp(ui.zoom * f, 0.25f, 64.0f);
                ui.centre = uv + (ui.centre - uv) / f;  // zoom about the cursor
                changed = true;
            }
            if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) ||
                ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
                ui.centre -=
                    glm::vec2(io.MouseDelta.x / size.x, io.MouseDelta.y / (size.y - 2.0f)) * 2.0f *
                    extent;
                changed = true;
            }
            const ImageSize sz = ui.image >= 0
                                     ? doc.scene().image_sizes[static_cast<std::size_t>(ui.image)]
                                     : ImageSize{};
            ImGui::SetTooltip(
                "uv %.3f, %.3f   texel %d, %d\nwheel zooms, middle or right drag "
                "pans",
                static_cast<double>(uv.x), static_cast<double>(uv.y),
                static_cast<int>(std::floor(uv.x * sz.width)),
                static_cast<int>(std::floor(uv.y * sz.height)));
        }
    }
    ImGui::End();
    return changed;
}

}  // namespace texstitch::editor
