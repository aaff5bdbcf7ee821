#include "common/paint/material.h"

#include <nlohmann/json.hpp>

#include "common/base/json_field.h"

namespace volpaint {

void to_json(nlohmann::json& j, const MaterialStyle& style) {
    j = nlohmann::json{{"name", style.name},
                       {"colour", style.colour},
                       {"opacity", style.opacity},
                       {"ramp", style.ramp}};
}

void from_json(const nlohmann::json& j, MaterialStyle& style) {
    style.name = json_field<std::string>(j, "name");
    style.colour = json_field<std::array<float, 3>>(j, "colour");
    style.opacity = json_field<float>(j, "opacity");
    // Files and scenes from before the ramp have none: they get today's default, the crisp one.
    style.ramp = json_field_or<OpacityRamp>(j, "ramp", OpacityRamp{});
}

}  // namespace volpaint
