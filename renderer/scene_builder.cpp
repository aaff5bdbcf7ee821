#include "renderer/scene_builder.h"

#include <algorithm>
#include <stdexcept>

#include "renderer/bake.h"

namespace volpaint {

glm::vec3 material_colour(std::size_t i) {
    static const glm::vec3 kPalette[] = {{1.0f, 0.78f, 0.6f},  {0.45f, 0.7f, 1.0f},
                                         {0.55f, 0.9f, 0.45f}, {1.0f, 0.45f, 0.4f},
                                         {0.9f, 0.8f, 0.3f},   {0.8f, 0.5f, 0.95f}};
    return kPalette[i % std::size(kPalette)];
}

RenderScene make_weight_scene(std::shared_ptr<const Volume> volume, const FeatureSpec& spec,
                              const std::vector<WeightSet>& weight_sets, LiveChoice choice,
                              const std::vector<MaterialStyle>& styles) {
    if (weight_sets.empty()) throw std::invalid_argument("weight scene: no weight sets");
    RenderScene scene;
    scene.volume = std::move(volume);
    scene.spec = spec;
    for (std::size_t i = 0; i < weight_sets.size(); ++i) {
        const WeightSet& w = weight_sets[i];
        Material m;
        m.id = w.material_id;
        m.name = "material " + std::to_string(w.material_id);
        m.colour = material_colour(i);
        m.opacity = 0.35f;
        if (i < styles.size()) {
            m.name = styles[i].name;
            m.colour = {styles[i].colour[0], styles[i].colour[1], styles[i].colour[2]};
            m.opacity = styles[i].opacity;
        }
        const bool live = choice == LiveChoice::LastLive && i + 1 == weight_sets.size();
        if (live) {
            m.kind = MaterialKind::Live;
            m.hidden = w.hidden;
        } else {
            m.kind = MaterialKind::Baked;
            m.probability = bake_probability(*scene.volume, spec, w);
        }
        scene.materials.push_back(std::move(m));
    }
    scene.validate();
    return scene;
}

RenderScene make_transfer_function_scene(std::shared_ptr<const Volume> volume) {
    RenderScene scene;
    scene.volume = std::move(volume);
    scene.spec = FeatureSpec{.channels = scene.volume->channels(),
                             .value = true,
                             .gradient = false,
                             .neighbours = 0,
                             .position = false};
    Material m;
    m.name = "1-D transfer function";
    m.kind = MaterialKind::TransferFunction;
    m.opacity = 0.25f;
    for (int i = 0; i < 256; ++i) {
        const float t = float(i) / 255.0f;
        const float a = std::clamp((t - 0.3f) / 0.4f, 0.0f, 1.0f);
        m.transfer_function.push_back({0.6f + 0.4f * t, 0.5f + 0.3f * t, 0.4f + 0.2f * t, a * a});
    }
    scene.materials.push_back(std::move(m));
    scene.validate();
    return scene;
}

}  // namespace volpaint
