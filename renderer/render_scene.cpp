#include "renderer/render_scene.h"

#include <stdexcept>

namespace volpaint {

namespace {
void validate_material(const Material& m, const Volume& volume, const FeatureSpec& spec) {
    const std::string who = "material '" + m.style.name + "' (id " + std::to_string(m.id) + ")";
    switch (m.kind) {
        case MaterialKind::Live:
            if (m.hidden <= 0)
                throw std::invalid_argument(who + ": live network has no hidden units");
            break;
        case MaterialKind::Baked:
            if (m.probability && m.weights)
                throw std::invalid_argument(who + ": baked from both probabilities and weights");
            if (m.probability && m.probability->size() != std::size_t(volume.dims().count()))
                throw std::invalid_argument(who + ": baked probability does not match the volume");
            if (m.weights && (!m.weights->shape_ok() || m.weights->inputs != spec.input_count()))
                throw std::invalid_argument(
                    who + ": baked weights have " + std::to_string(m.weights->inputs) +
                    " inputs, the feature spec " + std::to_string(spec.input_count()));
            break;
        case MaterialKind::TransferFunction:
            if (m.transfer_function.empty())
                throw std::invalid_argument(who + ": empty transfer function");
            if (spec.channels != 1)
                throw std::invalid_argument(who + ": 1-D transfer functions need a scalar volume");
            break;
    }
}
}  // namespace

void RenderScene::validate() const {
    if (!volume || volume->dims().count() == 0)
        throw std::invalid_argument("render scene: no volume");
    spec.validate();
    if (spec.channels != volume->channels())
        throw std::invalid_argument("render scene: feature spec has " +
                                    std::to_string(spec.channels) + " channels, volume has " +
                                    std::to_string(volume->channels()));
    if (volume_level < 0 ||
        (volume_level > 0 && (!source || volume_level >= int(source->layout().levels.size()))))
        throw std::invalid_argument("render scene: the volume is level " +
                                    std::to_string(volume_level) + " of a source that has none");
    const Dims held = source && volume_level > 0
                          ? source->layout().levels[std::size_t(volume_level)].dims
                          : (source ? source->layout().dims() : volume->dims());
    if (source && (held != volume->dims() || source->layout().channels != volume->channels()))
        throw std::invalid_argument("render scene: the voxel source " + source->name() + " level " +
                                    std::to_string(volume_level) + " is " + to_string(held) +
                                    ", the volume " + to_string(volume->dims()));
    if (volume_level > 0 && volume->channels() != 1)
        throw std::invalid_argument("render scene: a colour volume is not streamed in bricks");
    int live = 0;
    for (const auto& m : materials) {
        validate_material(m, *volume, spec);
        if (volume_level > 0 && m.probability)
            throw std::invalid_argument("render scene: material '" + m.style.name +
                                        "' is baked from probabilities of the held level only; "
                                        "a streamed scene bakes from weights");
        live += m.kind == MaterialKind::Live;
    }
    if (live > 1) throw std::invalid_argument("render scene: more than one live material");
}

Dims RenderScene::grid_dims() const {
    return volume_level > 0 ? source->layout().dims() : volume->dims();
}

Spacing RenderScene::grid_spacing() const {
    return volume_level > 0 ? source->layout().spacing : volume->spacing();
}

const Material* RenderScene::live_material() const {
    for (const auto& m : materials)
        if (m.kind == MaterialKind::Live) return &m;
    return nullptr;
}

}  // namespace volpaint
