#include "trainer/corrective/simulated_user.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "common/classify/slice_geometry.h"
#include "trainer/corrective/slice_choice.h"
#include "trainer/corrective/slice_regions.h"
#include "trainer/engine/engine.h"

namespace volpaint {

SimulatedUserKind simulated_user_from_string(const std::string& name) {
    if (name == "errors") return SimulatedUserKind::Errors;
    if (name == "suggestions") return SimulatedUserKind::Suggestions;
    throw std::invalid_argument("simulated user '" + name + "': want errors or suggestions");
}

namespace {

bool is_true(const LabelVolume& truth, std::int64_t i) {
    return truth.data()[std::size_t(i)] != 0;
}

bool predicted(std::span<const float> p, std::int64_t i) {
    return p[std::size_t(i)] >= 0.5f;
}

}  // namespace

std::vector<Stroke> clip_to_truth(const Stroke& disk, const LabelVolume& truth) {
    const bool material = disk.paint == Paint::Material;
    const Dims d = truth.dims();
    std::vector<Stroke> kept;
    for (const std::int64_t i : stroke_voxels(disk, d)) {  // exactly the voxels apply() paints
        if (is_true(truth, i) != material) continue;
        const std::array<std::int64_t, 3> at{i % d.x, (i / d.x) % d.y, i / (d.x * d.y)};
        kept.push_back({.axis = disk.axis, .center = at, .radius = 0, .paint = disk.paint});
    }
    return kept;
}

namespace {

struct LabelledRegion {
    SliceRegion region;
    Paint paint;
    std::shared_ptr<const SliceMask> mask;  // all the slice's regions of this paint
};

// The false-positive and false-negative regions of one slice, largest first.
std::vector<LabelledRegion> wrong_regions(std::span<const float> p, const LabelVolume& truth,
                                          int axis, std::int64_t index) {
    std::vector<LabelledRegion> out;
    for (const Paint paint : {Paint::Background, Paint::Material}) {
        const bool truly = paint == Paint::Material;  // a false negative is truly material
        auto mask = std::make_shared<const SliceMask>(
            mask_of_slice(truth.dims(), axis, index, [&](std::int64_t i) {
                return is_true(truth, i) == truly && predicted(p, i) != truly;
            }));
        for (const SliceRegion& r : connected_regions(*mask)) out.push_back({r, paint, mask});
    }
    std::stable_sort(out.begin(), out.end(), [](const LabelledRegion& a, const LabelledRegion& b) {
        return a.region.pixels > b.region.pixels;
    });
    return out;
}

struct RegionOnSlice {
    int axis = 0;
    std::int64_t index = 0;
    LabelledRegion region;
};

// Per axis, the slice with the most wrong voxels through the structure's box, and on it the
// largest wrong regions, at most options.disks_per_slice: where the user paints this round.
std::vector<RegionOnSlice> regions_to_paint(std::span<const float> p, const LabelVolume& truth,
                                            const SimulatedUserOptions& options) {
    const Dims dims = truth.dims();
    if (std::int64_t(p.size()) != dims.count())
        throw std::invalid_argument("simulated user: probabilities do not fit the ground truth");
    std::vector<float> wrong(p.size());
    for (std::int64_t i = 0; i < dims.count(); ++i)
        wrong[std::size_t(i)] = predicted(p, i) != is_true(truth, i);
    const auto box = bounding_box(dims, [&](std::int64_t i) { return is_true(truth, i); });
    const auto slices = heaviest_slices(dims, wrong, box);
    std::vector<RegionOnSlice> out;
    for (int axis = 0; axis < 3; ++axis) {
        const auto regions = wrong_regions(p, truth, axis, slices[axis]);
        for (std::size_t r = 0; r < regions.size() && int(r) < options.disks_per_slice; ++r)
            out.push_back({axis, slices[axis], regions[r]});
    }
    return out;
}

bool on(const SliceMask& m, std::int64_t u, std::int64_t v) {
    return u >= 0 && v >= 0 && u < m.width && v < m.height && m.on[std::size_t(v * m.width + u)];
}

// The pixels of the longest straight run of `mask` through (u, v) along one of 8 directions,
// from one end to the other.
std::vector<std::array<double, 2>> longest_run(const SliceMask& mask, std::int64_t u,
                                               std::int64_t v) {
    constexpr int kDirections[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
    const auto reach = [&](int du, int dv) {
        int n = 0;
        while (on(mask, u + (n + 1) * du, v + (n + 1) * dv)) ++n;
        return n;
    };
    int best = 0, back = 0, forth = 0;
    for (int d = 0; d < 4; ++d) {
        const int b = reach(-kDirections[d][0], -kDirections[d][1]);
        const int f = reach(kDirections[d][0], kDirections[d][1]);
        if (b + f > back + forth || d == 0) best = d, back = b, forth = f;
    }
    const int du = kDirections[best][0], dv = kDirections[best][1];
    return {{double(u - back * du), double(v - back * dv)},
            {double(u + forth * du), double(v + forth * dv)}};
}

// Dab centres from `from` to `to`, `spacing` apart, both ends included.
std::vector<std::array<double, 2>> dabs_along(std::array<double, 2> from, std::array<double, 2> to,
                                              double spacing) {
    const double length = std::hypot(to[0] - from[0], to[1] - from[1]);
    const int steps = int(std::floor(length / spacing));
    std::vector<std::array<double, 2>> out;
    for (int i = 0; i <= steps; ++i) {
        const double t = steps > 0 ? double(i) / steps : 0;
        out.push_back({from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1])});
    }
    return out;
}

}  // namespace

std::vector<Stroke> disks_at_errors(std::span<const float> p, const LabelVolume& truth,
                                    const SimulatedUserOptions& options) {
    std::vector<Stroke> disks;
    for (const RegionOnSlice& r : regions_to_paint(p, truth, options))
        disks.push_back(
            {.axis = r.axis,
             .center = slice_voxel(r.axis, r.index, r.region.region.u, r.region.region.v),
             .radius = options.disk_radius,
             .paint = r.region.paint});
    return disks;
}

std::vector<std::vector<Stroke>> drags_at_errors(std::span<const float> p, const LabelVolume& truth,
                                                 const SimulatedUserOptions& options) {
    const double spacing = std::max(0.5, options.disk_radius / 2);
    std::vector<std::vector<Stroke>> drags;
    for (const RegionOnSlice& r : regions_to_paint(p, truth, options)) {
        const auto ends = longest_run(*r.region.mask, r.region.region.u, r.region.region.v);
        std::vector<Stroke>& drag = drags.emplace_back();
        for (const auto& [u, v] : dabs_along(ends[0], ends[1], spacing))
            drag.push_back(
                {.axis = r.axis,
                 .center = slice_voxel(r.axis, r.index, std::llround(u), std::llround(v)),
                 .radius = options.disk_radius,
                 .paint = r.region.paint});
    }
    return drags;
}

std::vector<Stroke> disks_at_suggestions(std::span<const Suggestion> suggestions,
                                         const LabelVolume& truth,
                                         const SimulatedUserOptions& options) {
    std::vector<Stroke> disks;
    for (const Suggestion& s : suggestions) {
        const bool material = truth.at(s.voxel[0], s.voxel[1], s.voxel[2]) != 0;
        disks.push_back({.axis = s.axis,
                         .center = s.voxel,
                         .radius = options.disk_radius,
                         .paint = material ? Paint::Material : Paint::Background});
    }
    return disks;
}

namespace {
SuggestionOptions spots_like(const SimulatedUserOptions& options) {
    SuggestionOptions s;
    s.spots_per_slice = options.disks_per_slice;
    return s;
}
}  // namespace

SimulatedUser::SimulatedUser(const Engine& engine, const LabelVolume& truth,
                             SimulatedUserOptions options)
    : truth_(truth), options_(options) {
    if (truth.dims() != engine.dims())
        throw std::invalid_argument(
            "simulated user: the ground truth's grid differs from the volume's");
    if (options.kind == SimulatedUserKind::Suggestions)
        suggester_.emplace(engine, spots_like(options));
}

RoundPainted SimulatedUser::paint_round(Engine& engine) {
    const std::vector<float> p = engine.classify_volume(engine.materials().size() - 1);
    std::vector<std::vector<Stroke>> actions;  // each a click (one disk) or a drag (its dabs)
    if (suggester_) {
        for (const Stroke& disk :
             disks_at_suggestions(suggester_->suggest(engine, p), truth_, options_))
            actions.push_back({disk});
    } else if (options_.drags) {
        actions = drags_at_errors(p, truth_, options_);
    } else {
        for (const Stroke& disk : disks_at_errors(p, truth_, options_)) actions.push_back({disk});
    }
    RoundPainted painted;
    for (const std::vector<Stroke>& action : actions) {
        std::vector<Stroke> voxels;
        for (const Stroke& dab : action) {
            const std::vector<Stroke> kept = clip_to_truth(dab, truth_);
            voxels.insert(voxels.end(), kept.begin(), kept.end());
        }
        if (voxels.empty()) continue;
        engine.paint(voxels, /*continue_action=*/false);  // one action: undone as one
        ++painted.disks;
        painted.voxels += std::int64_t(voxels.size());
        painted.slices[action.front().axis] = action.front().center[action.front().axis];
    }
    return painted;
}

}  // namespace volpaint
