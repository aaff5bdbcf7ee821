#include "trainer/engine/engine_volume.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "common/volume/brick_cache.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/memory_budget.h"
#include "common/volume/open_source.h"
#include "common/volume/pyramid_source.h"
#include "common/volume/volume_hash.h"
#include "common/volume/volume_summary.h"
#include "common/volume/volume_window.h"

namespace volpaint {

namespace {

std::uint64_t level_bytes(const SourceLayout& layout, const SourceLevel& level) {
    return std::uint64_t(level.dims.count()) * voxel_bytes(layout);
}

// The finest level that fits `bytes`; a source with none that fits (one level only) is sampled on
// the lattice that makes it fit.
Volume read_overview(const VoxelSource& source, std::uint64_t bytes, std::array<int, 3>& factor) {
    const SourceLayout& layout = source.layout();
    for (std::size_t l = 0; l < layout.levels.size(); ++l)
        if (level_bytes(layout, layout.levels[l]) <= bytes) {
            factor = layout.levels[l].factor;
            return read_level(source, int(l));
        }
    int step = 2;
    const Dims d = layout.dims();
    while (std::uint64_t((d.x / step + 1) * (d.y / step + 1) * (d.z / step + 1)) *
               voxel_bytes(layout) >
           bytes)
        step *= 2;
    factor = {step, step, step};
    return sample_level0(source, factor);
}

}  // namespace

EngineVolume::EngineVolume(std::shared_ptr<const Volume> held)
    : held_(std::move(held)), overview_(held_) {
    if (!held_) throw std::invalid_argument("engine: no volume");
    source_ = std::make_shared<InMemorySource>(held_);
}

EngineVolume::EngineVolume(std::shared_ptr<const VoxelSource> source, std::uint64_t budget,
                           std::uint64_t overview_bytes)
    : source_(std::move(source)) {
    if (!source_) throw std::invalid_argument("engine: no volume");
    cached_ = std::make_shared<const BrickCache>(source_, budget);
    overview_ = std::make_shared<const Volume>(read_overview(*source_, overview_bytes, factor_));
}

const Volume& EngineVolume::volume() const {
    if (!held_)
        throw std::logic_error(source_->name() +
                               ": read in pieces (over the memory budget); this needs the "
                               "whole volume in memory");
    return *held_;
}

float EngineVolume::value(std::int64_t x, std::int64_t y, std::int64_t z, int c) const {
    if (held_) return held_->at(x, y, z, c);
    const SourceLayout& layout = source_->layout();
    std::vector<std::byte> bytes(voxel_bytes(layout));
    source_->read(0, {{x, y, z}, {x + 1, y + 1, z + 1}}, bytes);
    Volume one({1, 1, 1}, layout.channels, layout.spacing, layout.type, layout.map);
    std::memcpy(one.stored().data(), bytes.data(), bytes.size());
    return one.at(0, 0, 0, c);
}

EngineVolume open_engine_volume(const std::string& path, const LoadOptions& load,
                                const std::function<void(double)>& pyramid_progress) {
    std::shared_ptr<const VoxelSource> source = open_source(path, load);
    if (const auto* in_memory = dynamic_cast<const InMemorySource*>(source.get()))
        return EngineVolume(in_memory->shared_volume());
    const SourceLayout& l = source->layout();
    const std::uint64_t budget = memory_budget_of(load);
    if (std::uint64_t(l.dims().count()) * voxel_bytes(l) <= budget) {
        source.reset();  // the file's mapping goes before its voxels are read whole
        return EngineVolume(std::make_shared<const Volume>(load_volume(path, load)));
    }
    return EngineVolume(ensure_pyramid(std::move(source), path, pyramid_progress), budget);
}

std::string describe(const EngineVolume& volume) {
    if (volume.held()) return describe(volume.volume());
    const SourceLayout& l = volume.source().layout();
    const Dims d = l.dims(), o = volume.overview().dims();
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: %lld x %lld x %lld voxels, spacing %g x %g x %g mm, %d channel%s, %s, "
                  "read in pieces (%zu level%s; overview %lld x %lld x %lld held)",
                  volume.name().c_str(), static_cast<long long>(d.x), static_cast<long long>(d.y),
                  static_cast<long long>(d.z), l.spacing.x, l.spacing.y, l.spacing.z, l.channels,
                  l.channels == 1 ? "" : "s", to_string(l.type).c_str(), l.levels.size(),
                  l.levels.size() == 1 ? "" : "s", static_cast<long long>(o.x),
                  static_cast<long long>(o.y), static_cast<long long>(o.z));
    return line;
}

std::string source_hash(const EngineVolume& volume) {
    if (volume.held()) return format_volume_hash(volume_hash(volume.volume()));
    const SourceLayout& l = volume.source().layout();
    // Level 0's shape, type and map beside the overview's voxels: two files that differ only
    // below the overview's resolution share a hash only where their means agree too.
    const std::int64_t shape[] = {l.dims().x, l.dims().y, l.dims().z, l.channels,
                                  static_cast<std::int64_t>(l.type)};
    const double map[] = {l.map.slope, l.map.inter};
    std::vector<std::uint8_t> bytes(sizeof shape + sizeof map);
    std::memcpy(bytes.data(), shape, sizeof shape);
    std::memcpy(bytes.data() + sizeof shape, map, sizeof map);
    return format_volume_hash(xxh64(bytes, volume_hash(volume.overview())));
}

}  // namespace volpaint
