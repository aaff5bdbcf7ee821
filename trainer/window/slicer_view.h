#pragma once
// One axis-aligned slicer of the trainer window: which slice, zoom and pan, the textures it shows
// (grey + paint, classified), and the mapping from the mouse to a voxel.
#include <array>
#include <cstdint>
#include <optional>
#include <utility>

#include <imgui.h>

#include "trainer/engine/slice_plane.h"
#include "trainer/window/gl_texture.h"
#include "trainer/window/plane_classifier.h"
#include "trainer/window/slice_orientation.h"
#include "trainer/window/slicer_viewport.h"

namespace volpaint {

class Engine;

enum class ClassifiedView { SideBySide, Overlay, Uncertainty };

struct SlicerView {
    Plane plane = Plane::Axial;                   // the anatomical plane it shows
    int axis = 2;                                 // the voxel axis normal to it (frame.normal)
    SliceFrame frame;                             // how the slice is turned to show the plane
    std::array<int, 2> classified_size{1, 1};     // the classified texture's, colour bar included
    std::array<int, 2> classified_picture{1, 1};  // the slice's part of it
    // What Ctrl+wheel zooms between, and how far (screen pixels, each way) a pan may move the
    // slice: far enough to bring any corner of a 12x slice to the middle of an 8K screen.
    static constexpr float kMinZoom = 0.5f, kMaxZoom = 12.0f, kMaxPan = 16384.0f;

    std::int64_t index = 0;
    // The voxels of the plane at `index` it shows: level 0's, or the overview's while level 0's
    // is read (plane_loader.h); set before refresh_textures.
    SlicePlane shown_plane;
    float zoom = 1.0f;
    ImVec2 pan{0, 0};
    bool paint_dirty = true;
    bool classified_dirty = true;
    bool untrained = true;  // the shown material has no weights yet
    // The shown plane's classification (picture_size), when `classified` says it is one; while a
    // level-0 plane of a volume read in pieces is classified in the background, the last one.
    std::vector<float> probability;
    bool classified = false;
    bool classifying = false;  // a background classification of the shown plane is under way
    GlTexture slice_texture, classified_texture;
    ImVec2 image_min{0, 0}, image_max{0, 0};  // where the slice was drawn last frame
    ScreenRect pane;                          // the slice pane it was drawn in
    // Side by side, the classified pane's view (left of its colour bar) and where its picture
    // lay: the same field of view as the slice pane's (empty in the overlay view).
    ScreenRect classified_pane, classified_image;
    std::optional<ImVec2> ring;  // where the marker's ring was drawn last frame, if it was
    bool shown = true;  // false: across a one-voxel axis, it gets no cell (slicers_to_show)
    std::optional<ImVec2> last_dab;  // in voxel units, while a drag paints

    // Slice extent in voxels (width, height).
    std::array<std::int64_t, 2> extent(const Engine& engine) const;
    // The voxel under a screen point, if it lies on the slice.
    std::optional<std::array<std::int64_t, 3>> voxel_at(const Engine& engine, ImVec2 screen) const;
    // In-plane (u, v) of a screen point in voxel units (may lie outside).
    ImVec2 plane_at(const Engine& engine, ImVec2 screen) const;
    // The screen point of in-plane (u, v) in voxel units: plane_at's inverse.
    ImVec2 screen_at(const Engine& engine, ImVec2 plane) const;
    std::array<std::int64_t, 3> voxel_of(ImVec2 plane) const;
    // The screen point of a voxel's centre projected onto this slicer's plane (last frame's).
    ImVec2 screen_of(const Engine& engine, const std::array<std::int64_t, 3>& voxel) const;
    // The marker's ring: a disk of 4 voxels, as the simulated user paints, at least 6 pixels.
    float ring_radius(const Engine& engine) const;
    // Pans a zoomed or panned slicer, keeping its zoom, so that `voxel` shows in the slice pane
    // with room for its ring; a slicer at rest shows the whole slice already and stays.
    void bring_into_view(const Engine& engine, const std::array<std::int64_t, 3>& voxel);
    // Zoom and pan clamped to the ranges above: from the wheel, a drag, or a saved session.
    void set_pose(float new_zoom, ImVec2 new_pan);

    // The picture stride for a level-0 plane of a volume read in pieces at this zoom (1 where the
    // volume is held): one picture pixel per screen pixel of last frame's image.
    int stride_for(const Engine& engine) const;
    // Takes `next` as the plane shown, marking the textures dirty when it is another.
    void show_plane(SlicePlane next);
    // `grey_window`: the values shown black and white (the window and level).
    // `background` classifies level-0 planes of a volume read in pieces.
    void refresh_textures(const Engine& engine, std::size_t material, ClassifiedView view,
                          std::pair<float, float> grey_window, PlaneClassifier& background);
    // Draws the slice (and, side by side, its classification) into a box; returns true if hovered.
    // A marker (the suggested next stroke) shows as a ring when it lies on this slice.
    bool draw(const Engine& engine, ImVec2 box, ClassifiedView view,
              const std::array<std::int64_t, 3>& cursor,
              const std::optional<std::array<std::int64_t, 3>>& marker = std::nullopt);
};

}  // namespace volpaint
