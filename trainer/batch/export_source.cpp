#include "trainer/batch/export_source.h"

#include <algorithm>
#include <stdexcept>

#include "common/base/plane_slabs.h"
#include "common/classify/classify.h"
#include "common/features/features.h"
#include "common/volume/brick_grid.h"
#include "common/volume/volume_window.h"
#include "trainer/engine/engine.h"

namespace volpaint {

ExportSource export_source(const Engine& engine) {
    const EngineVolume& v = engine.voxels();
    ExportSource source{.volume = v.shared_volume(),
                        .voxels = v.held() ? nullptr : v.shared_source(),
                        .spec = engine.spec(),
                        .materials = {}};
    for (const PaintedMaterial& m : engine.materials())
        source.materials.push_back({.style = m.style, .weights = m.weights});
    return source;
}

Dims export_dims(const ExportSource& s) {
    return s.volume ? s.volume->dims() : s.voxels->layout().dims();
}

Spacing export_spacing(const ExportSource& s) {
    return s.volume ? s.volume->spacing() : s.voxels->layout().spacing;
}

Orientation export_orientation(const ExportSource& s) {
    return s.volume ? s.volume->orientation : s.voxels->layout().orientation;
}

ExportPlanes export_planes(const ExportSource& s, std::int64_t first, std::int64_t last) {
    if (s.volume) return {.held = s.volume, .window = {}, .origin = 0};
    const Dims d = s.voxels->layout().dims();
    Volume window =
        read_window(*s.voxels, {{0, 0, first}, {d.x, d.y, last}}, voxel_reach(s.spec.inputs()));
    const std::int64_t origin = window.placement.origin[2];
    return {.held = nullptr, .window = std::move(window), .origin = origin};
}

void classify_export_planes(const ExportSource& s, const ExportPlanes& planes, const WeightSet& w,
                            std::int64_t first, std::int64_t last, std::span<float> out) {
    const std::int64_t at = first - planes.origin;
    classify_planes(planes.volume(), s.spec, w, at, at + (last - first), out);
}

const ExportPlanes& PlaneWindows::covering(std::int64_t first, std::int64_t last) {
    if (source_.volume) {
        if (!planes_.held) planes_ = export_planes(source_, first, last);
        return planes_;
    }
    if (hi_ > lo_ && first >= lo_ && last <= hi_) return planes_;
    const std::int64_t nz = export_dims(source_).z;
    lo_ = first / kBrickEdge * kBrickEdge;
    hi_ = std::min(nz, std::max(last, lo_ + kBrickEdge));
    planes_ = export_planes(source_, lo_, hi_);
    return planes_;
}

std::vector<float> classify_material(const ExportSource& source, std::size_t m,
                                     const ClassifyProgress& progress) {
    const ExportMaterial& material = source.materials.at(m);
    if (!material.weights)
        throw std::logic_error("export: material '" + material.style.name + "' has no weights yet");
    const Dims d = export_dims(source);
    std::vector<float> p(static_cast<std::size_t>(d.count()));
    // About 1 MiB of probabilities a slab: a progress step every few tens of milliseconds,
    // each slab still wide enough to keep every core busy.
    const std::int64_t plane = d.x * d.y;
    PlaneWindows windows(source);
    for_each_plane_slab(d.z, planes_within(1 << 20, plane, sizeof(float)),
                        [&](std::int64_t first, std::int64_t last) {
                            const auto out = std::span(p).subspan(
                                std::size_t(first * plane), std::size_t((last - first) * plane));
                            classify_export_planes(source, windows.covering(first, last),
                                                   *material.weights, first, last, out);
                            if (progress) progress(double(last) / double(d.z));
                        });
    return p;
}

}  // namespace volpaint
