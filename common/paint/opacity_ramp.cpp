#include "common/paint/opacity_ramp.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace volpaint {

void OpacityRamp::validate() const {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo >= 0.0f && hi <= 1.0f &&
          hi - lo >= kMinWidth))
        throw std::invalid_argument("opacity ramp [" + std::to_string(lo) + ", " +
                                    std::to_string(hi) +
                                    "]: needs 0 <= lo < hi <= 1, at least 0.01 apart");
}

void to_json(nlohmann::json& j, const OpacityRamp& ramp) {
    j = nlohmann::json::array({ramp.lo, ramp.hi});
}

void from_json(const nlohmann::json& j, OpacityRamp& ramp) {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
        throw std::invalid_argument("an opacity ramp is [lo, hi], got " + j.dump());
    ramp = {j[0].get<float>(), j[1].get<float>()};
    ramp.validate();
}

OpacityRamp parse_opacity_ramp(const std::string& text) {
    if (text == "linear") return OpacityRamp::linear();
    const auto comma = text.find(',');
    try {
        if (comma == std::string::npos) throw std::invalid_argument("no comma");
        std::size_t used_t = 0, used_w = 0;
        const float t = std::stof(text.substr(0, comma), &used_t);
        const float w = std::stof(text.substr(comma + 1), &used_w);
        if (used_t != comma || used_w != text.size() - comma - 1)
            throw std::invalid_argument("trailing text");
        const OpacityRamp ramp{t - 0.5f * w, t + 0.5f * w};  // not clipped: refused if outside
        ramp.validate();
        return ramp;
    } catch (const std::exception& e) {
        throw std::invalid_argument("opacity ramp '" + text +
                                    "': expected 'linear' or THRESHOLD,WIDTH such as 0.5,0.2 (" +
                                    e.what() + ")");
    }
}

}  // namespace volpaint
