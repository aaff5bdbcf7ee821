#include "common/feature_spec.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace volpaint {

int FeatureSpec::input_count() const {
    int n = 0;
    if (value) n += channels;
    if (gradient && channels == 1) n += 1;
    n += neighbours * channels;
    if (position) n += 3;
    if (position_squared) n += 3;
    return n;
}

std::vector<std::string> FeatureSpec::input_names() const {
    static constexpr const char* kOffsets[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    const std::vector<std::string> suffix =
        channels == 1 ? std::vector<std::string>{""} : std::vector<std::string>{"_r", "_g", "_b"};
    std::vector<std::string> names;
    if (value)
        for (const auto& s : suffix) names.push_back("value" + s);
    if (gradient && channels == 1) names.push_back("grad");
    for (int i = 0; i < neighbours; ++i)
        for (const auto& s : suffix) {
            std::string name = "n";
            name += kOffsets[i % 6];
            name += std::to_string(1 + i / 6);
            name += s;
            names.push_back(std::move(name));
        }
    if (position) {
        names.push_back("pos_x");
        names.push_back("pos_y");
        names.push_back("pos_z");
    }
    if (position_squared) {
        names.push_back("pos_x2");
        names.push_back("pos_y2");
        names.push_back("pos_z2");
    }
    return names;
}

void FeatureSpec::validate() const {
    if (channels != 1 && channels != 3)
        throw std::invalid_argument("feature spec: channels must be 1 or 3, got " +
                                    std::to_string(channels));
    if (neighbours != 0 && neighbours != 6 && neighbours != 12)
        throw std::invalid_argument("feature spec: neighbours must be 0, 6 or 12, got " +
                                    std::to_string(neighbours));
    if (gradient && channels != 1)
        throw std::invalid_argument("feature spec: gradient magnitude is for scalar data only");
    if (input_count() == 0) throw std::invalid_argument("feature spec: no inputs enabled");
}

FeatureSpec FeatureSpec::paper_scalar() {
    return FeatureSpec{};
}

FeatureSpec FeatureSpec::recommended_scalar() {
    FeatureSpec s = paper_scalar();
    s.position_squared = true;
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
    j = nlohmann::json{{"channels", spec.channels},   {"value", spec.value},
                       {"gradient", spec.gradient},   {"neighbours", spec.neighbours},
                       {"position", spec.position},   {"position_squared", spec.position_squared},
                       {"inputs", spec.input_count()}};
}

void from_json(const nlohmann::json& j, FeatureSpec& spec) {
    FeatureSpec s;
    s.channels = j.at("channels").get<int>();
    s.value = j.at("value").get<bool>();
    s.gradient = j.at("gradient").get<bool>();
    s.neighbours = j.at("neighbours").get<int>();
    s.position = j.at("position").get<bool>();
    s.position_squared = j.value("position_squared", false);  // absent in older messages
    s.validate();
    spec = s;
}

}  // namespace volpaint
