#include "trainer/batch/stroke_script.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/paint/paint_limits.h"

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

void check_material_count(std::span<const StrokeScript> scripts) {
    std::size_t materials = 0;
    for (std::size_t i = 0; i < scripts.size(); ++i) {
        if (i > 0 && scripts[i].material == scripts[i - 1].material) continue;
        if (++materials > kMaxMaterials)
            throw StrokeError(scripts[i].path + ": starts material '" + scripts[i].material +
                              "', the " + std::to_string(materials) + "th; " +
                              material_limit_reason());
    }
}

void check_painted_voxels(std::span<const StrokeScript> scripts, Dims dims) {
    PaintLayer layer(dims);
    for (std::size_t i = 0; i < scripts.size(); ++i) {
        if (i > 0 && scripts[i].material != scripts[i - 1].material) layer.clear();
        for (const Stroke& s : scripts[i].file.strokes) layer.apply(s, 0);
        const std::int64_t painted = dims.count() - layer.count(Paint::None);
        if (const std::string why = painted_voxels_problem(painted); !why.empty())
            throw StrokeError(scripts[i].path + ": material '" + scripts[i].material +
                              "' would have " + why);
    }
}

StrokeScript read_stroke_script(const std::string& path) {
    const std::string text = read_stroke_text(path);
    StrokeScript script;
    script.path = path;
    script.file = parse_strokes(text, path);
    script.material =
        script.file.task.empty() ? std::filesystem::path(path).stem().string() : script.file.task;
    const auto j = nlohmann::json::parse(text, nullptr, false);  // valid: parse_strokes took it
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
