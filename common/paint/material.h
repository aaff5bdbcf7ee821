#pragma once
// How a classified material looks: the part of a material that the trainer, the wire and the
// renderer all share. Every other material type (the engine's, the session's, the SCENE
// message's, the renderer's) holds one of these as `style`, so converting between them copies one
// member.
#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "common/paint/opacity_ramp.h"

namespace volpaint {

struct MaterialStyle {
    std::string name = "material";
    std::array<float, 3> colour{1.0f, 0.6f, 0.7f};  // linear RGB in [0, 1]
    float opacity = 1.0f;                           // at full ramp, over one voxel of travel
    OpacityRamp ramp;                               // probability -> fraction of the opacity
    bool operator==(const MaterialStyle&) const = default;
};

// {"name": s, "colour": [r, g, b], "opacity": a, "ramp": [lo, hi]}: the same keys in a session's
// materials, a volpaint-weights/1 file's "materials" and a SCENE message's materials, which add
// their own keys beside them (from_json ignores keys it does not know).
void to_json(nlohmann::json& j, const MaterialStyle& style);
// Throws std::invalid_argument naming the missing or mistyped field.
void from_json(const nlohmann::json& j, MaterialStyle& style);

}  // namespace volpaint
