#include "common/features/normalisation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/features/features.h"

namespace volpaint {

namespace {

struct RunningMoments {
    double sum = 0, sum_sq = 0;
    std::int64_t count = 0;
    // Double: +-1e30 (even FLT_MAX) squared stays finite.
    void add(double v) {
        sum += v;
        sum_sq += v * v;
        ++count;
    }
};

float safe_scale(double mean, double stddev) {
    const double spread = stddev > 0 ? stddev : std::max(std::abs(mean), 1.0);
    const double s = 1.0 / spread;
    // A float scale must stay normal and finite: clamp to what float can carry.
    return static_cast<float>(std::clamp(s, 1e-36, 1e36));
}

Normalisation from_moments(const std::vector<RunningMoments>& moments) {
    Normalisation n;
    for (const auto& m : moments) {
        if (m.count == 0) {
            n.offset.push_back(0.0f);
            n.scale.push_back(1.0f);
            continue;
        }
        const double mean = m.sum / m.count;
        const double var = std::max(m.sum_sq / m.count - mean * mean, 0.0);
        // Spread below float resolution of the mean is rounding noise, not signal.
        const double stddev = std::sqrt(var) > std::abs(mean) * 1e-6 ? std::sqrt(var) : 0.0;
        n.offset.push_back(static_cast<float>(mean));
        n.scale.push_back(safe_scale(mean, stddev));
    }
    return n;
}

void accumulate(std::vector<RunningMoments>& moments, std::span<const float> row) {
    for (std::size_t i = 0; i < moments.size(); ++i)
        if (std::isfinite(row[i])) moments[i].add(row[i]);
}

std::int64_t lattice_step(std::int64_t extent, double per_axis) {
    return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent / per_axis)));
}

}  // namespace

Normalisation Normalisation::identity(int inputs) {
    return Normalisation{std::vector<float>(inputs, 0.0f), std::vector<float>(inputs, 1.0f)};
}

void Normalisation::apply(std::span<const float> raw, std::span<float> out) const {
    for (std::size_t i = 0; i < offset.size(); ++i) {
        const double v = (double(raw[i]) - offset[i]) * scale[i];
        out[i] = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
    }
}

Normalisation normalisation_from_volume(const Volume& volume, const FeatureSpec& spec,
                                        std::int64_t max_voxels) {
    const Dims& d = volume.dims();
    if (d.count() == 0) throw std::invalid_argument("normalisation: the volume is empty");
    const double per_axis = std::cbrt(static_cast<double>(std::max<std::int64_t>(max_voxels, 1)));
    const std::int64_t sx = lattice_step(d.x, per_axis), sy = lattice_step(d.y, per_axis),
                       sz = lattice_step(d.z, per_axis);
    const std::vector<FeatureInput> inputs = spec.inputs();
    std::vector<RunningMoments> moments(inputs.size());
    std::vector<float> row(inputs.size());
    // Offsetting the lattice by half a step keeps it symmetric inside the volume.
    for (std::int64_t z = sz / 2; z < d.z; z += sz)
        for (std::int64_t y = sy / 2; y < d.y; y += sy)
            for (std::int64_t x = sx / 2; x < d.x; x += sx) {
                extract_features(volume, inputs, x, y, z, row);
                accumulate(moments, row);
            }
    return from_moments(moments);
}

Normalisation normalisation_from_samples(std::span<const float> features, int inputs) {
    if (inputs <= 0) throw std::invalid_argument("normalisation: inputs must be positive");
    std::vector<RunningMoments> moments(inputs);
    for (std::size_t r = 0; r + inputs <= features.size(); r += inputs)
        accumulate(moments, features.subspan(r, inputs));
    return from_moments(moments);
}

}  // namespace volpaint
