#include "trainer/stroke_script.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace volpaint {

MaterialStyle default_style(std::size_t material_index, const std::string& name) {
    constexpr std::array<std::array<float, 3>, 4> kPalette = {
        {{1.0f, 0.55f, 0.75f}, {0.95f, 0.85f, 0.6f}, {0.5f, 0.8f, 1.0f}, {0.6f, 1.0f, 0.6f}}};
    return MaterialStyle{.name = name,
                         .colour = kPalette[material_index % kPalette.size()],
                         .opacity = material_index == 0 ? 1.0f : 0.25f};
}

StrokeScript read_stroke_script(const std::string& path, std::size_t material_index) {
    StrokeScript script;
    script.path = path;
    script.file = read_strokes(path);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const auto j = nlohmann::json::parse(text.str(), nullptr, false);
    std::string name =
        script.file.task.empty() ? std::filesystem::path(path).stem().string() : script.file.task;
    script.style = default_style(material_index, name);
    if (j.is_object() && j.contains("material")) {
        try {
            const auto& m = j.at("material");
            script.style.name = m.value("name", name);
            if (m.contains("colour"))
                script.style.colour = m.at("colour").get<std::array<float, 3>>();
            script.style.opacity = m.value("opacity", script.style.opacity);
            script.style_given = true;
        } catch (const nlohmann::json::exception& e) {
            throw StrokeError(path + ": bad 'material' object: " + e.what());
        }
        for (float c : script.style.colour)
            if (!(c >= 0 && c <= 1))
                throw StrokeError(path + ": material colour components must be in [0, 1]");
        if (!(script.style.opacity >= 0 && script.style.opacity <= 1))
            throw StrokeError(path + ": material opacity must be in [0, 1]");
    }
    return script;
}

}  // namespace volpaint
