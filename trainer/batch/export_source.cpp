#include "trainer/batch/export_source.h"

#include <algorithm>
#include <stdexcept>

#include "common/base/plane_slabs.h"
#include "common/classify/classify.h"
#include "trainer/engine/engine.h"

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
    for_each_plane_slab(d.z, planes_within(1 << 20, plane, sizeof(float)),
                        [&](std::int64_t first, std::int64_t last) {
                            const auto out = std::span(p).subspan(
                                std::size_t(first * plane), std::size_t((last - first) * plane));
                            classify_planes(volume, source.spec, *material.weights, first, last,
                                            out);
                            if (progress) progress(double(last) / double(d.z));
                        });
    return p;
}

}  // namespace volpaint
