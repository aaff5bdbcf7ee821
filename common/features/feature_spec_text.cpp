#include "common/features/feature_spec_text.h"

#include <sstream>
#include <stdexcept>

namespace volpaint {

namespace {
constexpr const char* kEncodingToken = "posenc";

// "posenc4" -> 4; 0 for any other token (validate rejects counts out of range).
int position_frequencies_of(const std::string& token) {
    const std::string prefix = kEncodingToken;
    if (token.size() <= prefix.size() || token.compare(0, prefix.size(), prefix) != 0) return 0;
    const std::string digits = token.substr(prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 2) return 0;
    return std::stoi(digits);
}
}  // namespace

FeatureSpec parse_feature_spec(const std::string& text) {
    if (text == "rgb6") return FeatureSpec::paper_rgb(6);
    if (text == "rgb12") return FeatureSpec::paper_rgb(12);
    if (text == "tf2d") return parse_feature_spec("value,gradient");
    FeatureSpec spec{
        .channels = 1, .value = false, .gradient = false, .neighbours = 0, .position = false};
    std::stringstream in(text);
    std::string token;
    for (bool first = true; std::getline(in, token, ','); first = false) {
        if (first && token == "paper")  // a preset only first: the tokens after it add to it
            spec = FeatureSpec::paper_scalar();
        else if (first && token == "recommended")
            spec = FeatureSpec::recommended_scalar();
        else if (token == "value")
            spec.value = true;
        else if (token == "gradient")
            spec.gradient = true;
        else if (token == "position")
            spec.position = true;
        else if (token == "position2")
            spec.position_squared = true;
        else if (const int f = position_frequencies_of(token); f > 0)
            spec.position_frequencies = f;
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
                "' (use tf2d, rgb6, rgb12, or a list of value, gradient, n0, n6, n12, "
                "position, position2, posenc1 .. posenc8, rgb, perhaps after paper or "
                "recommended)");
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
    if (spec.position_frequencies > 0) {
        std::string token = kEncodingToken;
        add(token += std::to_string(spec.position_frequencies));
    }
    return out;
}

}  // namespace volpaint
