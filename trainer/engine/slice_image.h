#pragma once
// Pictures of slices as the trainer shows them: the grey slice with paint on top, and the
// classified slice through the paper's colour bar (blue = not material, through red and green, to
// pink = material), with the bar drawn and labelled. Rows run top-down, higher voxel index on top.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/paint/paint_layer.h"
#include "common/volume/volume.h"

namespace volpaint {

struct RgbImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // width * height * 3
    RgbImage() = default;
    RgbImage(int w, int h) : width(w), height(h), rgb(std::size_t(w) * h * 3, 0) {}
    std::uint8_t* pixel(int x, int y) { return &rgb[(std::size_t(y) * width + x) * 3]; }
};

// The colour bar: p in [0, 1] to RGB.
std::array<std::uint8_t, 3> probability_colour(float p);
// Highlights probabilities near 0.5 (where more paint helps most): bright at 0.5, dark at 0 or 1.
std::array<std::uint8_t, 3> uncertainty_colour(float p);

// The grey slice, windowed to `range` (lo, hi): the engine's display_range(), computed once.
// With `stride`, every stride-th voxel along the slice's two axes.
RgbImage grey_slice(const Volume& volume, int axis, std::int64_t index,
                    std::pair<float, float> range, int stride = 1);
// Whether slice pixel (u, v) lies on a stripe of the hatching that marks "not material" paint:
// diagonal bands two voxels wide, two apart.
inline bool on_hatch_stripe(std::int64_t u, std::int64_t v) {
    return (u + v) % 4 < 2;
}
// Blends each painted voxel of the slice towards its material's `colour` (0..1) by `strength`
// (0..1): 0.6 for the live material's paint, less for a frozen material's, shown dimmed beneath
// it. Material paint is solid; "not material" paint is the same colour hatched (on_hatch_stripe
// at `strength`, the gaps at a fifth of it). `factor`: voxels per pixel along the picture's two
// axes, for a picture coarser than the slice (the overview's plane).
void tint_with_paint(RgbImage& img, const PaintLayer& paint, int axis, std::int64_t index,
                     const std::array<float, 3>& colour, float strength,
                     std::array<int, 2> factor = {1, 1});
// A probability slice (classify_slice layout) through the colour bar.
RgbImage probability_slice(std::span<const float> probability, Dims dims, int axis,
                           bool uncertainty = false);
// The image with the colour bar and its labels (0, 0.5, 1) to its right.
// With `uncertainty`, the bar shows the uncertainty view's colours over the same probabilities
// (brightest at 0.5), so that view has its own key.
RgbImage with_colour_bar(const RgbImage& image, bool uncertainty = false);
// Images side by side, separated by a dark gap.
RgbImage side_by_side(const std::vector<RgbImage>& images);

}  // namespace volpaint
