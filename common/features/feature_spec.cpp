#include "common/features/feature_spec.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace volpaint {

namespace {
// Neighbour k (0 <= k < 12): +x, -x, +y, -y, +z, -z at distance 1, then at distance 2.
Offset neighbour_offset(int k) {
    static constexpr Offset kUnit[] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                       {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    const int scale = 1 + k / 6;
    const Offset u = kUnit[k % 6];
    return {u.dx * scale, u.dy * scale, u.dz * scale};
}

void add_taps(std::vector<FeatureInput>& list, Offset offset, int channels) {
    for (int c = 0; c < channels; ++c)
        list.push_back({.kind = InputKind::Tap, .channel = c, .offset = offset});
}

void add_axes(std::vector<FeatureInput>& list, InputKind kind) {
    for (int a = 0; a < 3; ++a) list.push_back({.kind = kind, .axis = a});
}

void add_encodings(std::vector<FeatureInput>& list, int frequencies) {
    for (int a = 0; a < 3; ++a)
        for (int f = 0; f < frequencies; ++f)
            for (const InputKind kind : {InputKind::PositionSine, InputKind::PositionCosine})
                list.push_back({.kind = kind, .axis = a, .octave = f});
}
}  // namespace

std::vector<FeatureInput> FeatureSpec::inputs() const {
    std::vector<FeatureInput> list;
    if (value) add_taps(list, {}, channels);
    if (gradient && channels == 1) list.push_back({.kind = InputKind::GradientMagnitude});
    for (int k = 0; k < neighbours; ++k) add_taps(list, neighbour_offset(k), channels);
    if (position) add_axes(list, InputKind::Position);
    if (position_squared) add_axes(list, InputKind::PositionSquared);
    add_encodings(list, position_frequencies);
    return list;
}

int FeatureSpec::input_count() const {
    return static_cast<int>(inputs().size());
}

std::vector<std::string> FeatureSpec::input_names() const {
    std::vector<std::string> names;
    for (const FeatureInput& in : inputs()) names.push_back(in.name(channels));
    return names;
}

void FeatureSpec::validate() const {
    if (channels != 1 && channels != 3)
        throw std::invalid_argument("feature spec: channels must be 1 or 3, got " +
                                    std::to_string(channels));
    if (neighbours != 0 && neighbours != 6 && neighbours != 12)
        throw std::invalid_argument("feature spec: neighbours must be 0, 6 or 12, got " +
                                    std::to_string(neighbours));
    if (position_frequencies < 0 || position_frequencies > kMaxPositionFrequencies)
        throw std::invalid_argument("feature spec: position_frequencies must be 0 to " +
                                    std::to_string(kMaxPositionFrequencies) + ", got " +
                                    std::to_string(position_frequencies));
    if (gradient && channels != 1)
        throw std::invalid_argument("feature spec: gradient magnitude is for scalar data only");
    if (input_count() == 0) throw std::invalid_argument("feature spec: no inputs enabled");
}

FeatureSpec FeatureSpec::paper_scalar() {
    return FeatureSpec{};
}

FeatureSpec FeatureSpec::paper_squared_scalar() {
    FeatureSpec s = paper_scalar();
    s.position_squared = true;
    return s;
}

FeatureSpec FeatureSpec::recommended_scalar() {
    FeatureSpec s = paper_squared_scalar();
    s.position_frequencies = 3;
    return s;
}

FeatureSpec FeatureSpec::paper_rgb(int neighbours) {
    return FeatureSpec{.channels = 3,
                       .value = true,
                       .gradient = false,
                       .neighbours = neighbours,
                       .position = true};
}

void to_json(nlohmann::json& j, const FeatureSpec& spec) {
    j = nlohmann::json{{"channels", spec.channels},
                       {"value", spec.value},
                       {"gradient", spec.gradient},
                       {"neighbours", spec.neighbours},
                       {"position", spec.position},
                       {"position_squared", spec.position_squared},
                       {"position_frequencies", spec.position_frequencies},
                       {"inputs", spec.input_count()}};
}

void from_json(const nlohmann::json& j, FeatureSpec& spec) {
    FeatureSpec s;
    s.channels = j.at("channels").get<int>();
    s.value = j.at("value").get<bool>();
    s.gradient = j.at("gradient").get<bool>();
    s.neighbours = j.at("neighbours").get<int>();
    s.position = j.at("position").get<bool>();
    s.position_squared = j.value("position_squared", false);      // absent in older messages
    s.position_frequencies = j.value("position_frequencies", 0);  // likewise
    s.validate();
    spec = s;
}

}  // namespace volpaint
