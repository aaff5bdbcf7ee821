#include "trainer/batch/stroke_script.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/base/regular_file.h"

namespace volpaint {

MaterialStyle default_style(std::span<const Rgb> used, const std::string& name) {
    return MaterialStyle{.name = name,
                         .colour = next_material_colour(used),
                         .opacity = used.empty() ? 1.0f : 0.25f,
                         .ramp = {}};
}

MaterialStyle StrokeScript::style_for(std::span<const Rgb> used) const {
    MaterialStyle style = default_style(used, material);
    if (colour) style.colour = *colour;
    if (opacity) style.opacity = *opacity;
    return style;
}

StrokeScript read_stroke_script(const std::string& path) {
    if (const auto why = not_a_regular_file(path)) throw StrokeError(path + ": " + *why);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw StrokeError(path + ": cannot open for reading");
    std::stringstream text;
    text << in.rdbuf();
    StrokeScript script;
    script.path = path;
    script.file = parse_strokes(text.str(), path);
    script.material =
        script.file.task.empty() ? std::filesystem::path(path).stem().string() : script.file.task;
    const auto j =
        nlohmann::json::parse(text.str(), nullptr, false);  // valid: parse_strokes took it
    if (!j.contains("material")) return script;
    try {
        const auto& m = j.at("material");
        script.material = m.value("name", script.material);
        if (m.contains("colour")) script.colour = m.at("colour").get<std::array<float, 3>>();
        if (m.contains("opacity")) script.opacity = m.at("opacity").get<float>();
    } catch (const nlohmann::json::exception& e) {
        throw StrokeError(path + ": bad 'material' object: " + e.what());
    }
    if (script.colour)
        for (float c : *script.colour)
            if (!(c >= 0 && c <= 1))
                throw StrokeError(path + ": material colour components must be in [0, 1]");
    if (script.opacity && !(*script.opacity >= 0 && *script.opacity <= 1))
        throw StrokeError(path + ": material opacity must be in [0, 1]");
    return script;
}

}  // namespace volpaint
