#include "common/features/feature_spec_text.h"

#include <sstream>
#include <stdexcept>

namespace volpaint {

FeatureSpec parse_feature_spec(const std::string& text) {
    if (text == "paper") return FeatureSpec::paper_scalar();
    if (text == "recommended") return FeatureSpec::recommended_scalar();
    if (text == "rgb6") return FeatureSpec::paper_rgb(6);
    if (text == "rgb12") return FeatureSpec::paper_rgb(12);
    if (text == "tf2d") return parse_feature_spec("value,gradient");
    FeatureSpec spec{
        .channels = 1, .value = false, .gradient = false, .neighbours = 0, .position = false};
    std::stringstream in(text);
    std::string token;
    while (std::getline(in, token, ',')) {
        if (token == "value")
            spec.value = true;
        else if (token == "gradient")
            spec.gradient = true;
        else if (token == "position")
            spec.position = true;
        else if (token == "position2")
            spec.position_squared = true;
        else if (token == "rgb")
            spec.channels = 3;
        else if (token == "n0")
            spec.neighbours = 0;
        else if (token == "n6")
            spec.neighbours = 6;
        else if (token == "n12")
            spec.neighbours = 12;
        else
            throw std::invalid_argument(
                "feature spec '" + text + "': unknown feature '" + token +
                "' (use paper, recommended, value, tf2d, rgb6, rgb12, or a list of value, "
                "gradient, n0, n6, n12, position, position2, rgb)");
    }
    spec.validate();
    return spec;
}

std::string format_feature_spec(const FeatureSpec& spec) {
    std::string out = spec.channels == 3 ? "rgb" : "";
    auto add = [&out](const std::string& token) {
        if (!out.empty()) out += ',';
        out += token;
    };
    if (spec.value) add("value");
    if (spec.gradient) add("gradient");
    if (spec.neighbours) add(spec.neighbours == 6 ? "n6" : "n12");
    if (spec.position) add("position");
    if (spec.position_squared) add("position2");
    return out;
}

}  // namespace volpaint
