#include "trainer/export_source.h"

#include <algorithm>
#include <stdexcept>

#include "common/classify/classify.h"
#include "trainer/engine.h"

namespace volpaint {

ExportSource export_source(const Engine& engine) {
    ExportSource source{.volume = engine.shared_volume(), .spec = engine.spec(), .materials = {}};
    for (const PaintedMaterial& m : engine.materials())
        source.materials.push_back({.style = m.style, .weights = m.weights});
    return source;
}

std::vector<float> classify_material(const ExportSource& source, std::size_t m,
                                     const ClassifyProgress& progress) {
    const ExportMaterial& material = source.materials.at(m);
    if (!material.weights)
        throw std::logic_error("export: material '" + material.style.name + "' has no weights yet");
    const Volume& volume = *source.volume;
    const Dims d = volume.dims();
    std::vector<float> p(static_cast<std::size_t>(d.count()));
    // About 1 MiB of probabilities a slab: a progress step every few tens of milliseconds,
    // each slab still wide enough to keep every core busy.
    const std::int64_t plane = d.x * d.y;
    const std::int64_t slab = std::max<std::int64_t>(1, (std::int64_t{1} << 18) / plane);
    for (std::int64_t z = 0; z < d.z; z += slab) {
        const std::int64_t last = std::min(d.z, z + slab);
        classify_planes(
            volume, source.spec, *material.weights, z, last,
            std::span(p).subspan(std::size_t(z * plane), std::size_t((last - z) * plane)));
        if (progress) progress(double(last) / double(d.z));
    }
    return p;
}

}  // namespace volpaint
