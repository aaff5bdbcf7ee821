#include "common/learning/optimiser.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/base/enum_names.h"

namespace volpaint {

namespace {
constexpr float kBeta1 = 0.9f, kBeta2 = 0.999f, kEpsilon = 1e-8f;

constexpr EnumName<OptimiserKind> kOptimiserNames[] = {{OptimiserKind::SgdMomentum, "sgd"},
                                                       {OptimiserKind::Adam, "adam"}};
}  // namespace

std::string to_string(OptimiserKind kind) {
    return name_of(kOptimiserNames, kind);
}

OptimiserKind optimiser_from_string(const std::string& name) {
    if (const auto kind = value_named(kOptimiserNames, name)) return *kind;
    throw std::invalid_argument("unknown optimiser '" + name + "' (expected " +
                                names_listed(kOptimiserNames) + ")");
}

Optimiser::Optimiser(OptimiserKind kind, std::size_t parameters, float learning_rate,
                     float momentum)
    : kind_(kind),
      learning_rate_(learning_rate),
      momentum_(momentum),
      m_(parameters, 0.0f),
      v_(kind == OptimiserKind::Adam ? parameters : 0, 0.0f) {
    if (!(learning_rate > 0) || !std::isfinite(learning_rate))
        throw std::invalid_argument("optimiser: learning rate must be positive and finite");
}

void Optimiser::reset() {
    std::fill(m_.begin(), m_.end(), 0.0f);
    std::fill(v_.begin(), v_.end(), 0.0f);
    beta1_power_ = beta2_power_ = 1;
}

void Optimiser::step(std::span<float> params, std::span<const float> grad) {
    const std::size_t n = params.size();
    if (kind_ == OptimiserKind::SgdMomentum) {
        for (std::size_t i = 0; i < n; ++i) {
            m_[i] = momentum_ * m_[i] - learning_rate_ * grad[i];
            params[i] += m_[i];
        }
        return;
    }
    beta1_power_ *= kBeta1;
    beta2_power_ *= kBeta2;
    const float c1 = static_cast<float>(1.0 / (1.0 - beta1_power_));
    const float c2 = static_cast<float>(1.0 / (1.0 - beta2_power_));
    for (std::size_t i = 0; i < n; ++i) {
        m_[i] = kBeta1 * m_[i] + (1 - kBeta1) * grad[i];
        v_[i] = kBeta2 * v_[i] + (1 - kBeta2) * grad[i] * grad[i];
        params[i] -= learning_rate_ * (m_[i] * c1) / (std::sqrt(v_[i] * c2) + kEpsilon);
    }
}

}  // namespace volpaint
