#include "common/paint/background_prior.h"

#include <algorithm>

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
    for (int i = 0; i < pool; ++i) {
        const auto x = std::int64_t(random.below(std::uint64_t(d.x)));
        const auto y = std::int64_t(random.below(std::uint64_t(d.y)));
        const auto z = std::int64_t(random.below(std::uint64_t(d.z)));
        extract_features(volume, inputs, x, y, z, row);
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

SampleSet BackgroundPrior::with_prior(const SampleSet& painted) const {
    const std::vector<bool> outside = outside_material(painted);
    if (outside.empty()) return painted;
    SampleSet out = painted;
    // The pool is in random order: its first voxels outside are an even draw of them all.
    auto room = static_cast<std::size_t>(share_ * float(painted.size()));
    for (std::size_t i = 0; i < pool_.size() && room > 0; ++i)
        if (outside[i]) {
            out.add(pool_.row(i), false, kPriorGroup);
            --room;
        }
    return out;
}

std::size_t BackgroundPrior::added(const SampleSet& painted) const {
    return with_prior(painted).size() - painted.size();
}

}  // namespace volpaint
