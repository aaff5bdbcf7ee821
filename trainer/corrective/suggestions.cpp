#include "trainer/corrective/suggestions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/classify/slice_geometry.h"
#include "trainer/corrective/distance_transform.h"
#include "trainer/corrective/slice_choice.h"
#include "trainer/corrective/slice_regions.h"

namespace volpaint {

namespace {

// Where the live material could be: where the network calls it material, and its own paint.
std::vector<std::uint8_t> material_anchors(std::span<const float> p, const PaintLayer& paint) {
    std::vector<std::uint8_t> anchor(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) anchor[i] = p[i] >= 0.5f;
    for (const std::int64_t i : paint.painted())
        if (paint.at(i) == Paint::Material) anchor[std::size_t(i)] = 1;
    return anchor;
}

}  // namespace

std::vector<float> suggestion_scores(std::span<const float> p, std::span<const float> second,
                                     const PaintLayer& paint, const SuggestionOptions& options) {
    const Dims dims = paint.dims();
    if (std::int64_t(p.size()) != dims.count() || (!second.empty() && second.size() != p.size()))
        throw std::invalid_argument("suggestions: probabilities do not fit the paint layer");
    std::vector<std::uint8_t> painted(p.size());
    for (const std::int64_t i : paint.painted()) painted[std::size_t(i)] = 1;
    const std::vector<float> distance2 = squared_distance_to(painted, dims);
    const std::vector<float> anchor2 = squared_distance_to(material_anchors(p, paint), dims);
    const float reach = std::max(options.paint_reach, 1e-3f);
    const float anchor_reach = std::max(options.material_reach, 1e-3f);
    const float near = options.near_paint_share;
    std::vector<float> score(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        const float unsure = 1.0f - std::abs(2.0f * p[i] - 1.0f);
        const float disagree = second.empty() ? 0.0f : std::abs(p[i] - second[i]);
        const float far = std::min(std::sqrt(distance2[i]) / reach, 1.0f);
        // Doubt in the air far from the material (an early network's p = 0.5 everywhere) asks
        // nothing worth a stroke: only what lies near where the material could be counts.
        const float relevant = std::max(0.0f, 1.0f - std::sqrt(anchor2[i]) / anchor_reach);
        // Squared: the whole volume's faint doubt (p = 0.02 everywhere) must not outweigh a
        // patch of real doubt when slices are summed.
        const float doubt = std::max(unsure, disagree);
        score[i] = doubt * doubt * (near + (1.0f - near) * far) * relevant;
    }
    return score;
}

namespace {

// The heaviest high-score regions of one slice, as suggestions.
std::vector<Suggestion> spots_on_slice(std::span<const float> scores, Dims dims, int axis,
                                       std::int64_t index, const SuggestionOptions& options) {
    const auto [w, h] = slice_size(dims, axis);
    const std::vector<float> slice = values_of_slice(scores, dims, axis, index);
    const float best = *std::max_element(slice.begin(), slice.end());
    if (best <= 0) return {};
    SliceMask mask{.width = w, .height = h, .on = std::vector<std::uint8_t>(slice.size())};
    for (std::size_t i = 0; i < slice.size(); ++i)
        mask.on[i] = slice[i] >= options.region_share * best;
    std::vector<Suggestion> out;
    for (const SliceRegion& r : connected_regions(mask, slice)) {
        if (int(out.size()) == options.spots_per_slice) break;
        out.push_back(
            {.axis = axis, .voxel = slice_voxel(axis, index, r.u, r.v), .score = r.weight});
    }
    return out;
}

}  // namespace

std::vector<Suggestion> rank_suggestions(std::span<const float> scores, std::span<const float> p,
                                         Dims dims, const SuggestionOptions& options) {
    if (std::int64_t(scores.size()) != dims.count() || p.size() != scores.size())
        throw std::invalid_argument("suggestions: scores do not fit the volume");
    const auto box = bounding_box(dims, [&](std::int64_t i) { return p[std::size_t(i)] >= 0.5f; });
    const auto slices = heaviest_slices(dims, scores, box);
    std::vector<Suggestion> all;
    for (int axis = 0; axis < 3; ++axis) {
        const auto spots = spots_on_slice(scores, dims, axis, slices[axis], options);
        all.insert(all.end(), spots.begin(), spots.end());
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const Suggestion& a, const Suggestion& b) { return a.score > b.score; });
    return all;
}

}  // namespace volpaint
