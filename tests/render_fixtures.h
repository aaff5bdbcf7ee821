#pragma once
// Shared pieces of the renderer tests: small deterministic volumes and weights.
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "common/classify/classify.h"
#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "common/volume/phantom.h"
#include "renderer/render_scene.h"

namespace volpaint::test {

inline std::shared_ptr<const Volume> small_head(int size = 32) {
    return std::make_shared<Volume>(make_head_phantom(size, 3).volume);
}

// A material's probability at every voxel, made up front (Material::probability): what a
// caller hands the renderer instead of weights, for a test of the packing from probabilities.
inline std::shared_ptr<const std::vector<float>> probability_of(const Volume& volume,
                                                                const FeatureSpec& spec,
                                                                const WeightSet& weights) {
    auto p = std::make_shared<std::vector<float>>(std::size_t(volume.dims().count()));
    classify_volume(volume, spec, weights, *p);
    return p;
}

// Weights whose hidden activations span the sigmoid's useful range on 0..255 data.
inline WeightSet random_weights(const FeatureSpec& spec, int hidden, std::uint64_t seed,
                                std::uint64_t version = 1, std::uint32_t material = 1) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> g(0.0f, 1.0f);
    WeightSet w;
    w.material_id = material;
    w.version = version;
    w.inputs = spec.input_count();
    w.hidden = hidden;
    for (int i = 0; i < w.inputs * hidden; ++i) w.w1.push_back(0.03f * g(rng));
    for (int h = 0; h < hidden; ++h) {
        w.b1.push_back(g(rng));
        w.w2.push_back(3.0f * g(rng));
    }
    w.b2 = 0.5f * g(rng);
    return w;
}

// Mean of every channel of an RGB8 image, in 8-bit steps.
inline double mean_brightness(const std::vector<std::uint8_t>& img) {
    double s = 0;
    for (auto v : img) s += v;
    return s / double(img.size());
}

// The fraction of pixels whose red channel exceeds `threshold`: how much of the image a material
// covers (the backgrounds the tests use have little red).
inline double coverage(const std::vector<std::uint8_t>& img, int threshold) {
    int n = 0;
    for (std::size_t i = 0; i < img.size(); i += 3) n += img[i] > threshold;
    return double(n) / double(img.size() / 3);
}

inline RenderScene live_scene(std::shared_ptr<const Volume> volume, const FeatureSpec& spec,
                              int hidden, float opacity = 0.3f) {
    RenderScene s;
    s.volume = std::move(volume);
    s.spec = spec;
    Material m;
    m.id = 1;
    m.style = {.name = "live", .colour = {1.0f, 0.8f, 0.6f}, .opacity = opacity, .ramp = {}};
    m.kind = MaterialKind::Live;
    m.hidden = hidden;
    s.materials.push_back(m);
    return s;
}

}  // namespace volpaint::test
