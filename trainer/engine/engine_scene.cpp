#include "trainer/engine/engine_scene.h"

#include "trainer/engine/engine.h"

namespace volpaint {

protocol::Scene engine_scene(const Engine& engine, const protocol::VolumeIdentity& volume) {
    protocol::Scene scene;
    scene.volume = volume;
    scene.spec = engine.spec();
    for (const PaintedMaterial& m : engine.materials())
        scene.materials.push_back(
            {.id = m.id,
             .style = m.style,
             .frozen = m.frozen,
             .hidden = m.weights ? m.weights->hidden : engine.options().hidden});
    return scene;
}

}  // namespace volpaint
