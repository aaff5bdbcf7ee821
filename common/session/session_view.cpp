#include "common/session/session_view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/base/json_field.h"

namespace volpaint {

namespace {

std::string one_of(const nlohmann::json& j, const char* key,
                   std::initializer_list<const char*> names) {
    const auto value = json_field<std::string>(j, key);
    if (std::find(names.begin(), names.end(), value) != names.end()) return value;
    std::string list;
    for (const char* n : names) list += std::string(list.empty() ? "" : ", ") + "'" + n + "'";
    throw std::invalid_argument(std::string("field '") + key + "': '" + value + "' is not one of " +
                                list);
}

float finite_field(const nlohmann::json& j, const char* key) {
    const auto value = json_field<float>(j, key);
    if (!std::isfinite(value))
        throw std::invalid_argument(std::string("field '") + key + "': not a finite number");
    return value;
}

}  // namespace

void to_json(nlohmann::json& j, const SessionView& v) {
    nlohmann::json slicers = nlohmann::json::array();
    for (const SlicerPose& s : v.slicers)
        slicers.push_back({{"zoom", s.zoom}, {"pan", {s.pan_x, s.pan_y}}});
    j = {{"cursor", v.cursor}, {"brush_radius", v.brush_radius},
         {"paint", v.paint},   {"tool", v.tool},
         {"mode", v.mode},     {"shown_material", v.shown_material},
         {"slicers", slicers}, {"grey_window", nullptr}};
    if (v.grey_window) j["grey_window"] = *v.grey_window;
}

void from_json(const nlohmann::json& j, SessionView& v) {
    v.cursor = json_field<std::array<std::int64_t, 3>>(j, "cursor");
    v.brush_radius = finite_field(j, "brush_radius");
    v.paint = one_of(j, "paint", {"material", "not material"});
    v.tool = one_of(j, "tool", {"brush", "eraser"});
    v.mode = one_of(j, "mode", {"side by side", "overlay", "uncertainty"});
    v.shown_material = json_field<std::size_t>(j, "shown_material");
    const auto slicers = json_field<nlohmann::json>(j, "slicers");
    if (!slicers.is_array() || slicers.size() != 3)
        throw std::invalid_argument("field 'slicers': must list 3 slicers");
    for (std::size_t i = 0; i < 3; ++i)
        v.slicers[i] = json_section("slicers[" + std::to_string(i) + "]", [&] {
            const auto pan = json_field<std::array<float, 2>>(slicers[i], "pan");
            const float zoom = finite_field(slicers[i], "zoom");
            if (!(zoom > 0) || !std::isfinite(pan[0]) || !std::isfinite(pan[1]))
                throw std::invalid_argument("zoom must be positive and pan finite");
            return SlicerPose{zoom, pan[0], pan[1]};
        });
    v.grey_window.reset();
    if (j.contains("grey_window") && !j.at("grey_window").is_null())
        v.grey_window = json_field<std::array<float, 2>>(j, "grey_window");
}

}  // namespace volpaint
