#include "renderer/interactive_step.h"

#include <algorithm>

namespace volpaint {

float interactive_step(float rest, float current, bool moving, double last_ms, double budget_ms) {
    if (!moving || budget_ms <= 0) return rest;
    const float wanted = current * static_cast<float>(last_ms / budget_ms);
    return std::clamp(wanted, rest, std::max(rest, kMaxInteractiveStep));
}

}  // namespace volpaint
