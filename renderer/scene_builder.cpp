#include "renderer/scene_builder.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace volpaint {

namespace {
const WeightSet* find_weights(std::span<const WeightSet> weights, std::uint32_t id) {
    const auto it = std::find_if(weights.begin(), weights.end(),
                                 [id](const WeightSet& w) { return w.material_id == id; });
    return it == weights.end() ? nullptr : &*it;
}

MaterialStyle default_weight_style(std::size_t i, std::uint32_t id) {
    return {.name = "material " + std::to_string(id),
            .colour = material_colour(i),
            .opacity = 0.35f,
            .ramp = {}};
}
}  // namespace

std::array<float, 3> material_colour(std::size_t i) {
    static constexpr std::array<float, 3> kPalette[] = {{1.0f, 0.78f, 0.6f},  {0.45f, 0.7f, 1.0f},
                                                        {0.55f, 0.9f, 0.45f}, {1.0f, 0.45f, 0.4f},
                                                        {0.9f, 0.8f, 0.3f},   {0.8f, 0.5f, 0.95f}};
    return kPalette[i % std::size(kPalette)];
}

bool too_big_for_the_shader(const protocol::MaterialInfo& m, std::span<const WeightSet> weights,
                            int max_live_hidden) {
    if (max_live_hidden <= 0) return false;
    const WeightSet* w = find_weights(weights, m.id);
    return m.hidden > max_live_hidden || (w && w->hidden > max_live_hidden);
}

RenderScene build_render_scene(const protocol::Scene& scene, std::shared_ptr<const Volume> volume,
                               std::span<const WeightSet> weights, int max_live_hidden) {
    RenderScene out;
    out.volume = std::move(volume);
    out.spec = scene.spec;
    const protocol::MaterialInfo* live = nullptr;
    for (const auto& m : scene.materials)
        if (!m.frozen) live = &m;
    if (live && too_big_for_the_shader(*live, weights, max_live_hidden)) live = nullptr;
    for (const auto& info : scene.materials) {
        Material m;
        m.id = info.id;
        m.style = info.style;
        m.hidden = info.hidden;
        if (&info == live) {
            m.kind = MaterialKind::Live;
        } else {
            const WeightSet* w = find_weights(weights, info.id);
            if (!w || w->inputs != scene.spec.input_count()) continue;  // nothing to bake yet
            m.kind = MaterialKind::Baked;
            m.weights = std::make_shared<const WeightSet>(*w);  // the renderer bakes it
        }
        out.materials.push_back(std::move(m));
    }
    return out;
}

protocol::Scene weight_scene(const FeatureSpec& spec, const std::vector<WeightSet>& weight_sets,
                             LiveChoice choice, const std::vector<MaterialStyle>& styles) {
    if (weight_sets.empty()) throw std::invalid_argument("weight scene: no weight sets");
    protocol::Scene scene;
    scene.spec = spec;
    std::set<std::uint32_t> ids;
    for (std::size_t i = 0; i < weight_sets.size(); ++i) {
        const WeightSet& w = weight_sets[i];
        const std::string who = "weight scene: material " + std::to_string(w.material_id);
        if (!ids.insert(w.material_id).second) throw std::invalid_argument(who + " appears twice");
        if (w.inputs != spec.input_count())
            throw std::invalid_argument(who + " has " + std::to_string(w.inputs) +
                                        " inputs, the spec " + std::to_string(spec.input_count()));
        const bool live = choice == LiveChoice::LastLive && i + 1 == weight_sets.size();
        scene.materials.push_back(
            {.id = w.material_id,
             .style = i < styles.size() ? styles[i] : default_weight_style(i, w.material_id),
             .frozen = !live,
             .hidden = w.hidden});
    }
    return scene;
}

RenderScene make_weight_scene(std::shared_ptr<const Volume> volume, const FeatureSpec& spec,
                              const std::vector<WeightSet>& weight_sets, LiveChoice choice,
                              const std::vector<MaterialStyle>& styles) {
    RenderScene scene = build_render_scene(weight_scene(spec, weight_sets, choice, styles),
                                           std::move(volume), weight_sets);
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
    m.style.name = "1-D transfer function";
    m.kind = MaterialKind::TransferFunction;
    m.style.opacity = 0.25f;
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
