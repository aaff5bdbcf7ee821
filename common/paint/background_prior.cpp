#include "common/paint/background_prior.h"

#include <algorithm>
#include <array>

#include "common/base/random.h"
#include "common/features/features.h"
#include "common/volume/display_window.h"

namespace volpaint {

namespace {

// The index of each channel's own value among the spec's inputs; empty if a channel has none.
std::vector<int> value_inputs(const std::vector<FeatureInput>& inputs, int channels) {
    std::vector<int> out(std::size_t(channels), -1);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const FeatureInput& in = inputs[i];
        if (in.kind == InputKind::Tap && in.offset == Offset{} && in.channel < channels)
            out[std::size_t(in.channel)] = static_cast<int>(i);
    }
    if (std::count(out.begin(), out.end(), -1) > 0) out.clear();
    return out;
}

// Moves the voxel onto the box's boundary: each axis, with even odds, to its first or last slice
// (at least one axis), so faces, edges and corners are all drawn.
void snap_to_boundary(std::array<std::int64_t, 3>& at, const std::array<std::int64_t, 3>& size,
                      SplitMix64& random) {
    const std::uint64_t axes = 1 + random.below(7);  // a non-empty subset of {x, y, z}
    for (int a = 0; a < 3; ++a)
        if (axes & (1u << a)) at[a] = random.below(2) ? size[a] - 1 : 0;
}

float percentile(std::vector<float>& values, double q) {
    const std::size_t k = static_cast<std::size_t>(q * double(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
    return values[k];
}

}  // namespace

BackgroundPrior::BackgroundPrior(const Volume& volume, const FeatureSpec& spec, float margin,
                                 float share, int pool)
    : margin_(margin), share_(share) {
    const std::vector<FeatureInput> inputs = spec.inputs();
    value_inputs_ = value_inputs(inputs, volume.channels());
    if (margin_ < 0 || value_inputs_.empty() || pool <= 0) return;
    const DisplayWindow w = auto_window(volume);
    window_ = std::max(w.hi - w.lo, 1e-12f);
    pool_ = SampleSet(static_cast<int>(inputs.size()));
    const Dims& d = volume.dims();
    // Seeded by the volume's shape: the same volume gets the same pool in every run.
    SplitMix64 random(0x9e3779b9u ^ std::uint64_t(d.x * 73856093 ^ d.y * 19349663 ^ d.z));
    std::vector<float> row(inputs.size());
    const std::array<std::int64_t, 3> size{d.x, d.y, d.z};
    // After the pool drawn evenly, a quarter as many on the box's faces, edges and corners:
    // there the position inputs are at their extremes, where a network left alone extrapolates
    // the most, and an even draw has few voxels (a scalp painted all round the head otherwise
    // fills the box's corners).
    const int boundary = pool / 4;
    even_ = std::size_t(pool);
    for (int i = 0; i < pool + boundary; ++i) {
        std::array<std::int64_t, 3> at{};
        for (int a = 0; a < 3; ++a) at[a] = std::int64_t(random.below(std::uint64_t(size[a])));
        if (i >= pool) snap_to_boundary(at, size, random);
        extract_features(volume, inputs, at[0], at[1], at[2], row);
        pool_.add(row, false, kPriorGroup);
    }
}

std::vector<bool> BackgroundPrior::outside_material(const SampleSet& painted) const {
    if (pool_.size() == 0 || painted.material_count() == 0) return {};
    std::vector<bool> outside(pool_.size(), false);
    std::vector<float> values;
    values.reserve(painted.material_count());
    for (const int at : value_inputs_) {
        values.clear();
        for (std::size_t i = 0; i < painted.size(); ++i)
            if (painted.labels[i] != 0) values.push_back(painted.row(i)[std::size_t(at)]);
        const float margin = margin_ * window_;
        const float lo = percentile(values, 0.02) - margin;
        const float hi = percentile(values, 0.98) + margin;
        for (std::size_t i = 0; i < pool_.size(); ++i) {
            const float v = pool_.row(i)[std::size_t(at)];
            if (v < lo || v > hi) outside[i] = true;
        }
    }
    return outside;
}

std::vector<std::size_t> BackgroundPrior::chosen(const SampleSet& painted) const {
    const std::vector<bool> outside = outside_material(painted);
    std::vector<std::size_t> rows;
    if (outside.empty()) return rows;
    // Each part of the pool is in random order: its first voxels outside are an even draw of
    // them all. The boundary's allowance is a third of the even draw's, on top of it.
    const auto add_from = [&](std::size_t begin, std::size_t end, float share) {
        auto room = static_cast<std::size_t>(share * float(painted.size()));
        for (std::size_t i = begin; i < end && room > 0; ++i)
            if (outside[i]) {
                rows.push_back(i);
                --room;
            }
    };
    add_from(0, even_, share_);
    add_from(even_, pool_.size(), share_ / 3);
    return rows;
}

SampleSet BackgroundPrior::with_prior(SampleSet painted) const {
    const std::vector<std::size_t> rows = chosen(painted);
    for (const std::size_t i : rows) painted.add(pool_.row(i), false, kPriorGroup);
    return painted;
}

std::size_t BackgroundPrior::added(const SampleSet& painted) const {
    return chosen(painted).size();
}

}  // namespace volpaint
