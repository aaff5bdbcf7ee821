#include "renderer/bake.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <thread>

#include "common/features.h"

namespace volpaint {

namespace {
void classify_slabs(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                    std::span<float> out, std::int64_t z0, std::int64_t z1) {
    const Dims d = volume.dims();
    std::vector<float> features(std::size_t(spec.input_count()));
    for (std::int64_t z = z0; z < z1; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x) {
                extract_features(volume, spec, x, y, z, features);
                out[std::size_t((z * d.y + y) * d.x + x)] = weights.evaluate(features);
            }
}
}  // namespace

void classify_volume_reference(const Volume& volume, const FeatureSpec& spec,
                               const WeightSet& weights, std::span<float> out) {
    if (!weights.shape_ok() || weights.inputs != spec.input_count())
        throw std::invalid_argument("bake: weights of material " +
                                    std::to_string(weights.material_id) + " have " +
                                    std::to_string(weights.inputs) + " inputs, the spec has " +
                                    std::to_string(spec.input_count()));
    if (out.size() != std::size_t(volume.dims().count()))
        throw std::invalid_argument("bake: output size does not match the volume");
    const std::int64_t depth = volume.dims().z;
    const std::int64_t threads = std::clamp<std::int64_t>(std::thread::hardware_concurrency(), 1,
                                                          std::max<std::int64_t>(depth, 1));
    std::vector<std::jthread> workers;
    for (std::int64_t t = 0; t < threads; ++t)
        workers.emplace_back(classify_slabs, std::cref(volume), std::cref(spec), std::cref(weights),
                             out, depth * t / threads, depth * (t + 1) / threads);
}

std::shared_ptr<const std::vector<float>> bake_probability(const Volume& volume,
                                                           const FeatureSpec& spec,
                                                           const WeightSet& weights) {
    auto p = std::make_shared<std::vector<float>>(std::size_t(volume.dims().count()));
    classify_volume_reference(volume, spec, weights, *p);
    return p;
}

}  // namespace volpaint
