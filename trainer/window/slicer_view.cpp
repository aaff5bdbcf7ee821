#include "trainer/window/slicer_view.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/classify/slice_geometry.h"
#include "common/features/features.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/slice_image.h"

namespace volpaint {

std::array<std::int64_t, 2> SlicerView::extent(const Engine& engine) const {
    return slice_size(engine.dims(), axis);
}

ImVec2 SlicerView::plane_at(const Engine& engine, ImVec2 screen) const {
    const auto [w, h] = extent(engine);
    const float fx = (screen.x - image_min.x) / std::max(1.0f, image_max.x - image_min.x);
    const float fy = (screen.y - image_min.y) / std::max(1.0f, image_max.y - image_min.y);
    const auto [fa, fb] = slice_fractions(frame, fx, fy);
    return {fa * float(w), fb * float(h)};
}

ImVec2 SlicerView::screen_at(const Engine& engine, ImVec2 plane) const {
    const auto [w, h] = extent(engine);
    const auto [fx, fy] = screen_fractions(frame, plane.x / float(w), plane.y / float(h));
    return {image_min.x + fx * (image_max.x - image_min.x),
            image_min.y + fy * (image_max.y - image_min.y)};
}

std::array<std::int64_t, 3> SlicerView::voxel_of(ImVec2 p) const {
    const auto u = static_cast<std::int64_t>(std::floor(p.x));
    const auto v = static_cast<std::int64_t>(std::floor(p.y));
    return slice_voxel(axis, index, u, v);
}

ImVec2 SlicerView::screen_of(const Engine& engine, const std::array<std::int64_t, 3>& voxel) const {
    const int lower = axis == 0 ? 1 : 0, higher = axis == 2 ? 1 : 2;  // the slice's u, v axes
    return screen_at(engine, {float(voxel[lower]) + 0.5f, float(voxel[higher]) + 0.5f});
}

float SlicerView::ring_radius(const Engine& engine) const {
    const auto [w, h] = extent(engine);
    const std::int64_t across = frame.right == (axis == 0 ? 1 : 0) ? w : h;  // voxels
    return std::max(6.0f, 4.0f * (image_max.x - image_min.x) / float(across));
}

void SlicerView::bring_into_view(const Engine& engine, const std::array<std::int64_t, 3>& voxel) {
    if (zoom <= 1.0f && pan.x == 0 && pan.y == 0) return;
    // The ring whole inside, and a little of what surrounds it.
    const float margin = ring_radius(engine) + 8;
    pan = pan_to_show(pan, screen_of(engine, voxel), pane, margin);
}

std::optional<std::array<std::int64_t, 3>> SlicerView::voxel_at(const Engine& engine,
                                                                ImVec2 screen) const {
    const ImVec2 p = plane_at(engine, screen);
    const auto [w, h] = extent(engine);
    if (p.x < 0 || p.y < 0 || p.x >= float(w) || p.y >= float(h)) return std::nullopt;
    return voxel_of(p);
}

int SlicerView::stride_for(const Engine& engine) const {
    if (engine.voxels().held()) return 1;
    const auto [w, h] = extent(engine);
    const float pixels = std::max(image_max.x - image_min.x, image_max.y - image_min.y);
    return picture_stride(std::max(w, h), pixels);
}

void SlicerView::show_plane(SlicePlane next) {
    const SlicePlane& now = shown_plane;
    if (next.voxels == now.voxels && next.axis == now.axis && next.index == now.index &&
        next.local_index == now.local_index && next.stride == now.stride)
        return;
    shown_plane = std::move(next);
    paint_dirty = classified_dirty = true;
}

// Whether the shown plane is classified on the background thread: a level-0 plane of a volume read
// in pieces (held volumes' slices and overview planes take milliseconds).
bool classified_in_background(const Engine& engine, const SlicePlane& plane) {
    return !engine.voxels().held() && plane.full_resolution();
}

void SlicerView::refresh_textures(const Engine& engine, std::size_t material, ClassifiedView view,
                                  std::pair<float, float> grey_window,
                                  PlaneClassifier& background) {
    const bool overlay = view == ClassifiedView::Overlay;
    if (!shown_plane.shows(axis, index))  // not handed one: level 0's, read here
        show_plane(full_plane(engine.voxels(), axis, index, voxel_reach(engine.spec().inputs())));
    const std::size_t shown = std::min(material, engine.materials().size() - 1);
    const auto [w, h] = picture_size(shown_plane);
    const Dims picture = picture_dims(shown_plane);
    if (auto r = background.take(axis); r && r->plane.voxels == shown_plane.voxels &&
                                        r->plane.index == shown_plane.index &&
                                        r->plane.stride == shown_plane.stride) {
        probability = std::move(r->probability);
        classified = true;
        classifying = false;
        classified_dirty = true;  // show it
        if (engine.materials()[shown].weights &&
            r->weights != engine.materials()[shown].weights) {  // newer ones came meanwhile
            background.request(axis, shown_plane, engine.spec(), engine.materials()[shown].weights);
            classifying = true;
        }
    } else if (classified_dirty && classified_in_background(engine, shown_plane) &&
               engine.materials()[shown].weights) {
        if (probability.size() != std::size_t(w * h)) classified = false;  // another plane's
        if (!classifying || !classified) {
            background.request(axis, shown_plane, engine.spec(), engine.materials()[shown].weights);
            classifying = true;
        }
        if (classified) classified_dirty = false;  // the last picture stays until the new one
    } else if (classified_dirty) {
        probability.assign(std::size_t(w * h), 0.0f);
        classified = engine.classify_plane(shown, shown_plane, probability);
        classifying = false;
    }
    if (!paint_dirty && !classified_dirty) return;
    if (probability.size() != std::size_t(w * h)) probability.assign(std::size_t(w * h), 0.0f);
    const std::vector<float>& p = probability;
    if (paint_dirty || (classified_dirty && overlay)) {
        // Frozen materials' paint stays in view, dimmed, beneath the live material's.
        RgbImage grey = grey_plane(shown_plane, grey_window);
        const auto factor = picture_factor(shown_plane);
        for (const PaintedMaterial& m : engine.materials())
            if (m.frozen)
                tint_with_paint(grey, m.paint, axis, index, m.style.colour, 0.25f, factor);
        tint_with_paint(grey, engine.live().paint, axis, index, engine.live().style.colour, 0.6f,
                        factor);
        if (overlay && classified) {
            const RgbImage cls = probability_slice(p, picture, axis);
            for (std::size_t i = 0; i < grey.rgb.size(); ++i)
                grey.rgb[i] = static_cast<std::uint8_t>(0.55f * grey.rgb[i] + 0.45f * cls.rgb[i]);
        }
        slice_texture.upload(grey);
        paint_dirty = false;
    }
    if (classified_dirty) {
        // Before any weights the pane is dark grey, not the colour bar's blue, which would
        // read as "nothing here is material".
        RgbImage cls = probability_slice(p, picture, axis, view == ClassifiedView::Uncertainty);
        if (!classified) std::fill(cls.rgb.begin(), cls.rgb.end(), std::uint8_t{40});
        untrained = !engine.materials()[shown].weights;
        const RgbImage barred = with_colour_bar(cls, view == ClassifiedView::Uncertainty);
        classified_size = {barred.width, barred.height};
        classified_picture = {cls.width, cls.height};
        classified_texture.upload(barred);
        classified_dirty = false;
    }
}

namespace {
ImTextureID texture_id(const GlTexture& t) {
    return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t.id()));
}

// The slice texture (its image in UV [0, u_max] x [0, v_max]) turned by the frame into the
// screen rectangle [lo, hi]: each corner gets the texel the frame puts there.
void add_turned_image(ImDrawList* dl, ImTextureID texture, const SliceFrame& f, ImVec2 lo,
                      ImVec2 hi, float u_max = 1, float v_max = 1) {
    const auto uv = [&](float sx, float sy) {
        const auto [fa, fb] = slice_fractions(f, sx, sy);
        return ImVec2(fa * u_max, (1 - fb) * v_max);  // texture rows: the highest index on top
    };
    dl->AddImageQuad(texture, lo, {hi.x, lo.y}, hi, {lo.x, hi.y}, uv(0, 0), uv(1, 0), uv(1, 1),
                     uv(0, 1));
}

void add_edge_labels(ImDrawList* dl, const SliceFrame& f, ImVec2 lo, ImVec2 hi) {
    const ImU32 colour = IM_COL32(255, 230, 120, 230);
    const float mx = 0.5f * (lo.x + hi.x), my = 0.5f * (lo.y + hi.y);
    const char left[2] = {f.horizontal[0], 0}, right[2] = {f.horizontal[1], 0};
    const char top[2] = {f.vertical[0], 0}, bottom[2] = {f.vertical[1], 0};
    dl->AddText({lo.x + 3, my - 7}, colour, left);
    dl->AddText({hi.x - 11, my - 7}, colour, right);
    dl->AddText({mx - 4, lo.y + 2}, colour, top);
    dl->AddText({mx - 4, hi.y - 16}, colour, bottom);
}
}  // namespace

bool SlicerView::draw(const Engine& engine, ImVec2 box, ClassifiedView view,
                      const std::array<std::int64_t, 3>& cursor,
                      const std::optional<std::array<std::int64_t, 3>>& marker) {
    const auto [w, h] = extent(engine);
    const int lower = axis == 0 ? 1 : 0;  // the voxel axis along the texture's u
    // On screen the frame's right and up axes run across and up, in millimetres: a volume of
    // 0.5 x 0.5 x 3 mm voxels is not shown squashed.
    const Spacing& sp = engine.voxels().spacing();
    const float mm[3] = {sp.x, sp.y, sp.z};
    const float across = float(frame.right == lower ? w : h) * mm[frame.right],
                tall = float(frame.right == lower ? h : w) * mm[frame.up];
    const bool side = view != ClassifiedView::Overlay;
    const float panes = side ? 2.0f : 1.0f;
    const float fit = std::min((box.x / panes - 8) / across, (box.y - 8) / tall);
    const ImVec2 size{across * fit * zoom, tall * fit * zoom};
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("slice", ImVec2(box.x / panes, box.y),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 clip_max{origin.x + box.x / panes, origin.y + box.y};
    dl->PushClipRect(origin, clip_max, true);
    pane = {origin, clip_max};
    image_min = {origin.x + (box.x / panes - size.x) / 2 + pan.x,
                 origin.y + (box.y - size.y) / 2 + pan.y};
    image_max = {image_min.x + size.x, image_min.y + size.y};
    add_turned_image(dl, texture_id(slice_texture), frame, image_min, image_max);
    // Crosshairs: where the other two slicers' planes cut this one.
    const ImVec2 c = screen_of(engine, cursor);
    const ImU32 cross = IM_COL32(255, 220, 60, 140);
    dl->AddLine({c.x, image_min.y}, {c.x, image_max.y}, cross);
    dl->AddLine({image_min.x, c.y}, {image_max.x, c.y}, cross);
    ring.reset();
    const ImU32 ring_colour = IM_COL32(80, 255, 120, 230);
    if (marker && (*marker)[axis] == index) {  // a ring of the simulated user's disk
        ring = screen_of(engine, *marker);
        dl->AddCircle(*ring, ring_radius(engine), ring_colour, 24, 2.0f);
    }
    add_edge_labels(dl, frame, image_min, image_max);
    static constexpr const char* kPlanes[] = {"sagittal", "coronal", "axial"};
    static constexpr char kAxes[] = {'x', 'y', 'z'};
    char label[96];
    // A plane shown from the overview says so until level 0's is in.
    const bool coarse = shown_plane.shows(axis, index) && !shown_plane.full_resolution();
    std::snprintf(label, sizeof label, "%s (%c)  %lld%s", kPlanes[static_cast<int>(plane)],
                  kAxes[axis], static_cast<long long>(index),
                  coarse ? "  (coarse: reading full resolution)" : "");
    dl->AddText({origin.x + 4, origin.y + 2}, IM_COL32(230, 230, 230, 255), label);
    dl->PopClipRect();
    classified_pane = classified_image = {};
    if (side) {
        ImGui::SameLine(0, 0);
        const ImVec2 o2 = ImGui::GetCursorScreenPos();
        ImGui::Dummy(ImVec2(box.x / 2, box.y));
        // The classified texture is the slice with a colour bar to its right (with_colour_bar).
        const float u_max = float(classified_picture[0]) / float(classified_size[0]);
        const float v_max = float(classified_picture[1]) / float(classified_size[1]);
        // The classified pane is the slice pane scaled down just enough to leave room for the
        // bar, and shows what the slice pane shows: the same part of the slice (zoom and pan),
        // only smaller, so a zoomed-in spot can be read in both. The bar keeps the unzoomed
        // picture's height, its texels square: (W - w) across, h rows down.
        const float pane_w = box.x / 2, rest_h = size.y / zoom;
        const float bar_at_full = float(classified_size[0] - classified_picture[0]) * rest_h /
                                  float(classified_picture[1]);
        constexpr float kGap = 4;
        const float scale = std::max(0.1f, (pane_w - kGap) / (pane_w + bar_at_full));
        const float bar = bar_at_full * scale;
        const ImVec2 view_min{o2.x, o2.y + box.y * (1 - scale) / 2};
        classified_pane = {view_min, {view_min.x + pane_w * scale, view_min.y + box.y * scale}};
        classified_image =
            same_field_of_view(pane, {image_min, image_max}, classified_pane.min, scale);
        const ImVec2 cmin = classified_image.min, cmax = classified_image.max;
        dl->PushClipRect(classified_pane.min, classified_pane.max, true);
        add_turned_image(dl, texture_id(classified_texture), frame, cmin, cmax, u_max, v_max);
        if (ring) {  // the same ring on the classification, at the same spot
            const ImVec2 m = carried_point(pane, *ring, classified_pane.min, scale);
            dl->AddCircle(m, ring_radius(engine) * scale, ring_colour, 24, 2.0f);
        }
        if (untrained) {
            const char* note = "not trained yet: paint material and not material";
            const ImVec2 t = ImGui::CalcTextSize(note);
            dl->AddText({0.5f * (cmin.x + cmax.x - t.x), 0.5f * (cmin.y + cmax.y - t.y)},
                        IM_COL32(220, 220, 220, 255), note);
        }
        dl->PopClipRect();
        // Beside the picture where its right edge shows (unzoomed), else beside the pane.
        const float bar_x = std::clamp(cmax.x, classified_pane.min.x, classified_pane.max.x) + kGap;
        const float bar_h = rest_h * scale;
        const float bar_y = o2.y + (box.y - bar_h) / 2;
        dl->AddImage(texture_id(classified_texture), {bar_x, bar_y}, {bar_x + bar, bar_y + bar_h},
                     {u_max, 0}, {1, v_max});
    }
    return hovered;
}

void SlicerView::set_pose(float new_zoom, ImVec2 new_pan) {
    zoom = std::clamp(new_zoom, kMinZoom, kMaxZoom);
    pan = {std::clamp(new_pan.x, -kMaxPan, kMaxPan), std::clamp(new_pan.y, -kMaxPan, kMaxPan)};
}

}  // namespace volpaint
