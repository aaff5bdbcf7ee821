#include "trainer/slicer_view.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "trainer/engine.h"
#include "trainer/slice_image.h"

namespace volpaint {

std::array<std::int64_t, 2> SlicerView::extent(const Engine& engine) const {
    return slice_size(engine.volume().dims(), axis);
}

ImVec2 SlicerView::plane_at(const Engine& engine, ImVec2 screen) const {
    const auto [w, h] = extent(engine);
    const float fx = (screen.x - image_min.x) / std::max(1.0f, image_max.x - image_min.x);
    const float fy = (screen.y - image_min.y) / std::max(1.0f, image_max.y - image_min.y);
    // Rows are drawn top-down with the highest index on top.
    return {fx * float(w), (1.0f - fy) * float(h)};
}

std::array<std::int64_t, 3> SlicerView::voxel_of(ImVec2 p) const {
    const auto u = static_cast<std::int64_t>(std::floor(p.x));
    const auto v = static_cast<std::int64_t>(std::floor(p.y));
    return slice_voxel(axis, index, u, v);
}

std::optional<std::array<std::int64_t, 3>> SlicerView::voxel_at(const Engine& engine,
                                                                ImVec2 screen) const {
    const ImVec2 p = plane_at(engine, screen);
    const auto [w, h] = extent(engine);
    if (p.x < 0 || p.y < 0 || p.x >= float(w) || p.y >= float(h)) return std::nullopt;
    return voxel_of(p);
}

void SlicerView::refresh_textures(const Engine& engine, std::size_t material, ClassifiedView view) {
    const bool overlay = view == ClassifiedView::Overlay;
    if (!paint_dirty && !classified_dirty) return;
    const std::size_t shown = std::min(material, engine.materials().size() - 1);
    const auto [w, h] = extent(engine);
    std::vector<float> p(static_cast<std::size_t>(w * h), 0.0f);
    const bool classified = engine.classify_slice(shown, axis, index, p);
    if (paint_dirty || (classified_dirty && overlay)) {
        RgbImage grey =
            grey_slice(engine.volume(), &engine.live().paint, axis, index, engine.display_range());
        if (overlay && classified) {
            const RgbImage cls = probability_slice(p, engine.volume().dims(), axis);
            for (std::size_t i = 0; i < grey.rgb.size(); ++i)
                grey.rgb[i] = static_cast<std::uint8_t>(0.55f * grey.rgb[i] + 0.45f * cls.rgb[i]);
        }
        slice_texture.upload(grey);
        paint_dirty = false;
    }
    if (classified_dirty) {
        const RgbImage cls =
            probability_slice(p, engine.volume().dims(), axis, view == ClassifiedView::Uncertainty);
        classified_texture.upload(with_colour_bar(cls));
        classified_dirty = false;
    }
}

bool SlicerView::draw(const Engine& engine, ImVec2 box, ClassifiedView view,
                      const std::array<std::int64_t, 3>& cursor,
                      const std::optional<std::array<std::int64_t, 3>>& marker) {
    const auto [w, h] = extent(engine);
    const bool side = view != ClassifiedView::Overlay;
    const float panes = side ? 2.0f : 1.0f;
    const float fit = std::min((box.x / panes - 8) / float(w), (box.y - 8) / float(h));
    const ImVec2 size{float(w) * fit * zoom, float(h) * fit * zoom};
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("slice", ImVec2(box.x / panes, box.y),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 clip_max{origin.x + box.x / panes, origin.y + box.y};
    dl->PushClipRect(origin, clip_max, true);
    image_min = {origin.x + (box.x / panes - size.x) / 2 + pan.x,
                 origin.y + (box.y - size.y) / 2 + pan.y};
    image_max = {image_min.x + size.x, image_min.y + size.y};
    dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(slice_texture.id())),
                 image_min, image_max);
    // Crosshairs: where the other two slicers' planes cut this one.
    const int u_axis = axis == 0 ? 1 : 0, v_axis = axis == 2 ? 1 : 2;
    const float cx = image_min.x + (float(cursor[u_axis]) + 0.5f) / float(w) * size.x;
    const float cy = image_max.y - (float(cursor[v_axis]) + 0.5f) / float(h) * size.y;
    const ImU32 cross = IM_COL32(255, 220, 60, 140);
    dl->AddLine({cx, image_min.y}, {cx, image_max.y}, cross);
    dl->AddLine({image_min.x, cy}, {image_max.x, cy}, cross);
    if (marker && (*marker)[axis] == index) {  // a ring of the simulated user's disk, 4 voxels
        const float mx = image_min.x + (float((*marker)[u_axis]) + 0.5f) / float(w) * size.x;
        const float my = image_max.y - (float((*marker)[v_axis]) + 0.5f) / float(h) * size.y;
        dl->AddCircle({mx, my}, std::max(6.0f, 4.0f * size.x / float(w)),
                      IM_COL32(80, 255, 120, 230), 24, 2.0f);
    }
    static constexpr const char* kNames[] = {"sagittal (x)", "coronal (y)", "axial (z)"};
    char label[64];
    std::snprintf(label, sizeof label, "%s  %lld", kNames[axis], static_cast<long long>(index));
    dl->AddText({origin.x + 4, origin.y + 2}, IM_COL32(230, 230, 230, 255), label);
    dl->PopClipRect();
    if (side) {
        ImGui::SameLine(0, 0);
        const ImVec2 o2 = ImGui::GetCursorScreenPos();
        ImGui::Dummy(ImVec2(box.x / 2, box.y));
        const float bar_scale = float(std::max<std::int64_t>(1, h / 120));
        const float bar_extra = (6 * bar_scale + 4 + 13 * bar_scale + 4) / float(w);
        const ImVec2 csize{size.x / zoom * (1 + bar_extra) * 0.9f, size.y / zoom * 0.9f};
        const ImVec2 cmin{o2.x + (box.x / 2 - csize.x) / 2, o2.y + (box.y - csize.y) / 2};
        dl->AddImage(
            reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(classified_texture.id())),
            cmin, {cmin.x + csize.x, cmin.y + csize.y});
    }
    return hovered;
}

}  // namespace volpaint
