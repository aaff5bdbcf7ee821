#include "common/learning/network.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/base/random.h"

namespace volpaint {

Network::Network(int inputs, int hidden, std::uint64_t seed)
    : inputs_(inputs), hidden_(hidden), params_(std::size_t(hidden) * (inputs + 2) + 1, 0.0f) {
    if (inputs <= 0 || hidden <= 0)
        throw std::invalid_argument("network: inputs and hidden units must be positive, got " +
                                    std::to_string(inputs) + " and " + std::to_string(hidden));
    SplitMix64 rng(seed);
    const float r1 = 1.0f / std::sqrt(static_cast<float>(inputs));
    const float r2 = 1.0f / std::sqrt(static_cast<float>(hidden));
    for (int h = 0; h < hidden; ++h) {
        for (int i = 0; i < inputs; ++i) params_[w1_at(h, i)] = rng.uniform(-r1, r1);
        params_[w2_at(h)] = rng.uniform(-r2, r2);
    }
}

float Network::logit(std::span<const float> x) const {
    float z = params_[b2_at()];
    for (int h = 0; h < hidden_; ++h) {
        float a = params_[b1_at(h)];
        const float* w = &params_[w1_at(h, 0)];
        for (int i = 0; i < inputs_; ++i) a += w[i] * x[i];
        z += params_[w2_at(h)] * stable_sigmoid(a);
    }
    return z;
}

double Network::accumulate_gradient(std::span<const float> x, float target, float weight,
                                    std::span<float> grad) const {
    constexpr int kMaxHidden = 256;
    if (hidden_ > kMaxHidden) throw std::invalid_argument("network: too many hidden units");
    float s[kMaxHidden];
    float z = params_[b2_at()];
    for (int h = 0; h < hidden_; ++h) {
        float a = params_[b1_at(h)];
        const float* w = &params_[w1_at(h, 0)];
        for (int i = 0; i < inputs_; ++i) a += w[i] * x[i];
        s[h] = stable_sigmoid(a);
        z += params_[w2_at(h)] * s[h];
    }
    const float dz = weight * (stable_sigmoid(z) - target);
    grad[b2_at()] += dz;
    for (int h = 0; h < hidden_; ++h) {
        grad[w2_at(h)] += dz * s[h];
        const float da = dz * params_[w2_at(h)] * s[h] * (1.0f - s[h]);
        grad[b1_at(h)] += da;
        float* g = &grad[w1_at(h, 0)];
        for (int i = 0; i < inputs_; ++i) g[i] += da * x[i];
    }
    return weight * cross_entropy_from_logit(z, target);
}

WeightSet Network::export_folded(const Normalisation& norm, std::uint32_t material_id,
                                 std::uint64_t version) const {
    if (norm.size() != inputs_)
        throw std::invalid_argument("network: normalisation has " + std::to_string(norm.size()) +
                                    " features, the network " + std::to_string(inputs_));
    WeightSet ws;
    ws.material_id = material_id;
    ws.version = version;
    ws.inputs = inputs_;
    ws.hidden = hidden_;
    ws.w1.resize(std::size_t(hidden_) * inputs_);
    ws.b1.resize(hidden_);
    ws.w2.resize(hidden_);
    // w (x - o) s = (w s) x - (w s o): the bias absorbs the offsets.
    for (int h = 0; h < hidden_; ++h) {
        double bias = params_[b1_at(h)];
        for (int i = 0; i < inputs_; ++i) {
            const double w = double(params_[w1_at(h, i)]) * norm.scale[i];
            ws.w1[w1_at(h, i)] = static_cast<float>(w);
            bias -= w * norm.offset[i];
        }
        ws.b1[h] = static_cast<float>(bias);
        ws.w2[h] = params_[w2_at(h)];
    }
    ws.b2 = params_[b2_at()];
    return ws;
}

void Network::import_folded(const WeightSet& ws, const Normalisation& norm) {
    if (ws.inputs != inputs_ || ws.hidden != hidden_ || !ws.shape_ok() || norm.size() != inputs_)
        throw std::invalid_argument("network: weights of shape " + std::to_string(ws.inputs) + "-" +
                                    std::to_string(ws.hidden) + "-1 do not fit a " +
                                    std::to_string(inputs_) + "-" + std::to_string(hidden_) +
                                    "-1 network");
    for (int h = 0; h < hidden_; ++h) {
        double bias = ws.b1[h];
        for (int i = 0; i < inputs_; ++i) {
            const double w = ws.w1[w1_at(h, i)];
            bias += w * norm.offset[i];
            params_[w1_at(h, i)] = static_cast<float>(w / norm.scale[i]);
        }
        params_[b1_at(h)] = static_cast<float>(bias);
        params_[w2_at(h)] = ws.w2[h];
    }
    params_[b2_at()] = ws.b2;
}

}  // namespace volpaint
