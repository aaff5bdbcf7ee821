#include "trainer/window/voxel_readout.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "common/features/features.h"
#include "common/volume/orientation.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/slice_plane.h"

namespace volpaint {

namespace {
std::string formatted(const char* format, auto... values) {
    char text[128];
    std::snprintf(text, sizeof text, format, values...);
    return text;
}

std::string value_text(const Volume& v, std::int64_t x, std::int64_t y, std::int64_t z) {
    if (v.channels() == 1) return formatted("%.6g", double(v.at(x, y, z)));
    return formatted("%.6g,%.6g,%.6g", double(v.at(x, y, z, 0)), double(v.at(x, y, z, 1)),
                     double(v.at(x, y, z, 2)));
}
std::string world_text(const EngineVolume& volume, const std::array<std::int64_t, 3>& voxel) {
    const auto [x, y, z] = voxel;
    const auto world = world_of(voxel_to_world(volume.overview().orientation, volume.spacing()),
                                double(x), double(y), double(z));
    return formatted("voxel %lld,%lld,%lld  world %.1f,%.1f,%.1f mm  value ",
                     static_cast<long long>(x), static_cast<long long>(y),
                     static_cast<long long>(z), world[0], world[1], world[2]);
}

// The overview's voxel over this one: what shows until level 0's plane is in.
std::string coarse_readout(const EngineVolume& volume, const std::array<std::int64_t, 3>& voxel) {
    const Volume& o = volume.overview();
    const auto f = volume.overview_factor();
    const Dims& d = o.dims();
    const std::int64_t at[3] = {std::min(d.x - 1, voxel[0] / f[0]),
                                std::min(d.y - 1, voxel[1] / f[1]),
                                std::min(d.z - 1, voxel[2] / f[2])};
    return world_text(volume, voxel) + value_text(o, at[0], at[1], at[2]) + " (coarse)";
}
}  // namespace

std::string voxel_readout(const Engine& engine, const std::array<std::int64_t, 3>& voxel,
                          const SlicePlane* plane) {
    const auto inputs = engine.spec().inputs();
    const EngineVolume& volume = engine.voxels();
    const bool on_plane = plane && plane->full_resolution() && plane->voxels &&
                          plane->index == voxel[std::size_t(plane->axis)];
    if (!volume.held() && !on_plane) return coarse_readout(volume, voxel);
    const Volume& v = volume.held() ? volume.volume() : *plane->voxels;
    const std::int64_t x = voxel[0] - v.placement.origin[0], y = voxel[1] - v.placement.origin[1],
                       z = voxel[2] - v.placement.origin[2];
    std::string line = world_text(volume, voxel) + value_text(v, x, y, z);
    std::vector<float> features(inputs.size());
    for (const PaintedMaterial& m : engine.materials()) {
        line += "  " + m.style.name + " ";
        if (m.weights) extract_features(v, inputs, x, y, z, features, m.weights->box);
        line += m.weights && m.weights->inputs == int(features.size())
                    ? formatted("%.2f", double(m.weights->evaluate(features)))
                    : std::string("-");
    }
    return line;
}

}  // namespace volpaint
