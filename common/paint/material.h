#pragma once
// How a classified material looks: the part of a material that the trainer, the wire and the
// renderer all share. Every other material type (the engine's, the session's, the SCENE
// message's, the renderer's) holds one of these as `style`, so converting between them copies one
// member.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "common/paint/opacity_ramp.h"

namespace volpaint {

// The most materials a scene, a session, a run of stroke files and the wire may hold. A renderer
// evaluates the live material in its fragment shader and bakes every frozen one into a texture of
// its own, one texture unit each (renderer/components/baked_materials.h: units 4 to 11, after the
// tap textures and before the transfer function's, within the 16 that OpenGL 3.3 guarantees a
// fragment shader), so it shows 8 frozen materials and the live one; a tenth would be refused by
// every renderer. Each material also keeps its paint on the trainer, 5 bytes a voxel (35 MB on
// Colin27, 670 MB on a 512^3 volume). The label map's uint8 (255 labels) is not what binds.
inline constexpr std::size_t kMaxMaterials = 9;
// "at most 9 materials (a renderer bakes 8 frozen ones and evaluates the live one)": the reason
// every refusal of a tenth material gives.
std::string material_limit_reason();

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
