#pragma once
// How a material's probability becomes opacity. The paper uses the probability itself, so every
// voxel the network is unsure of adds haze and no empty space can be skipped; a ramp from `lo`
// to `hi` (default 0.4 to 0.6) draws the network's p = 0.5 surface crisply and leaves what is
// below `lo` transparent. {0, 1} is the paper's linear mapping.
#include <algorithm>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace volpaint {

struct OpacityRamp {
    float lo = 0.4f, hi = 0.6f;

    static constexpr float kMinWidth = 0.01f;
    static OpacityRamp linear() { return {0.0f, 1.0f}; }
    static OpacityRamp around(float threshold, float width) {  // clipped to [0, 1]
        return {std::max(0.0f, threshold - 0.5f * width), std::min(1.0f, threshold + 0.5f * width)};
    }

    // Monotonic in p, so the ramp of an upper bound is an upper bound (brick skipping uses it).
    float operator()(float p) const { return std::clamp((p - lo) / (hi - lo), 0.0f, 1.0f); }
    bool is_linear() const { return lo == 0.0f && hi == 1.0f; }
    // Throws std::invalid_argument unless 0 <= lo, lo + kMinWidth <= hi, hi <= 1.
    void validate() const;
    bool operator==(const OpacityRamp&) const = default;
};

// [lo, hi]. Throws std::invalid_argument for anything else or a ramp validate() refuses.
void to_json(nlohmann::json& j, const OpacityRamp& ramp);
void from_json(const nlohmann::json& j, OpacityRamp& ramp);

// "linear", or "T,W": threshold T and width W (e.g. "0.5,0.2"), as the renderer's --ramp and the
// trainer's flags take it. Throws std::invalid_argument naming the text.
OpacityRamp parse_opacity_ramp(const std::string& text);

}  // namespace volpaint
