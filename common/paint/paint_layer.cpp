#include "common/paint/paint_layer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/features/features.h"
#include "common/volume/brick_grid.h"
#include "common/volume/volume_window.h"

namespace volpaint {

PaintLayer::PaintLayer(Dims dims)
    : dims_(dims),
      blocks_{(dims.x + kBlockEdge - 1) / kBlockEdge, (dims.y + kBlockEdge - 1) / kBlockEdge,
              (dims.z + kBlockEdge - 1) / kBlockEdge} {}

namespace {
// Calls on_voxel(linear index) for each voxel of the stroke's disk inside a volume of `dims`.
template <class OnVoxel>
std::int64_t for_each_disk_voxel(const Stroke& s, Dims dims, OnVoxel on_voxel) {
    if (s.axis < 0 || s.axis > 2) throw std::invalid_argument("paint: stroke axis must be 0..2");
    const std::int64_t extent[3] = {dims.x, dims.y, dims.z};
    const int u = (s.axis + 1) % 3, v = (s.axis + 2) % 3;  // the in-plane axes
    if (s.center[s.axis] < 0 || s.center[s.axis] >= extent[s.axis]) return 0;
    // Clamped so that the integer radius cannot overflow; the loops clamp to the plane anyway.
    const double r_plane = double(std::max(extent[u], extent[v]));
    const auto r = static_cast<std::int64_t>(std::floor(std::min(s.radius, 2 * r_plane)));
    const double r2 = s.radius * s.radius;
    std::int64_t touched = 0;
    std::int64_t p[3];
    p[s.axis] = s.center[s.axis];
    for (std::int64_t a = std::max<std::int64_t>(0, s.center[u] - r);
         a <= std::min(extent[u] - 1, s.center[u] + r); ++a)
        for (std::int64_t b = std::max<std::int64_t>(0, s.center[v] - r);
             b <= std::min(extent[v] - 1, s.center[v] + r); ++b) {
            const double du = double(a - s.center[u]), dv = double(b - s.center[v]);
            if (du * du + dv * dv > r2) continue;
            p[u] = a;
            p[v] = b;
            on_voxel(static_cast<std::size_t>((p[2] * dims.y + p[1]) * dims.x + p[0]));
            ++touched;
        }
    return touched;
}
}  // namespace

template <class OnVoxel>
std::int64_t PaintLayer::for_each_voxel(const Stroke& s, OnVoxel on_voxel) const {
    return for_each_disk_voxel(s, dims_, on_voxel);
}

std::int64_t painted_voxel_count(std::span<const Stroke> strokes, Dims dims) {
    PaintLayer layer(dims);
    for (const Stroke& s : strokes) layer.apply(s, 0);
    return layer.count(Paint::Material) + layer.count(Paint::Background);
}

std::vector<std::int64_t> stroke_voxels(const Stroke& stroke, Dims dims) {
    std::vector<std::int64_t> out;
    for_each_disk_voxel(stroke, dims, [&](std::size_t i) { out.push_back(std::int64_t(i)); });
    return out;
}

std::pair<std::int64_t, int> PaintLayer::block_of(std::int64_t linear) const {
    const std::int64_t x = linear % dims_.x, y = (linear / dims_.x) % dims_.y,
                       z = linear / (dims_.x * dims_.y);
    const std::int64_t block =
        ((z / kBlockEdge) * blocks_[1] + y / kBlockEdge) * blocks_[0] + x / kBlockEdge;
    const auto at = static_cast<int>(((z % kBlockEdge) * kBlockEdge + y % kBlockEdge) * kBlockEdge +
                                     x % kBlockEdge);
    return {block, at};
}

std::int64_t PaintLayer::voxel_of(std::int64_t block, int at) const {
    const std::int64_t bx = block % blocks_[0], by = (block / blocks_[0]) % blocks_[1],
                       bz = block / (blocks_[0] * blocks_[1]);
    return linear(bx * kBlockEdge + at % kBlockEdge,
                  by * kBlockEdge + (at / kBlockEdge) % kBlockEdge,
                  bz * kBlockEdge + at / (kBlockEdge * kBlockEdge));
}

PaintLayer::Cell PaintLayer::cell(std::int64_t linear) const {
    const auto [block, at] = block_of(linear);
    const auto it = cells_.find(block);
    if (it == cells_.end()) return {};
    return {it->second->paint[std::size_t(at)], it->second->stroke[std::size_t(at)]};
}

Paint PaintLayer::at(std::int64_t linear) const {
    return cell(linear).paint;
}

std::int32_t PaintLayer::stroke_at(std::int64_t linear) const {
    return cell(linear).stroke;
}

void PaintLayer::set(std::int64_t linear, Paint paint, std::int32_t stroke) {
    const auto [block, at] = block_of(linear);
    auto it = cells_.find(block);
    if (it == cells_.end()) {
        if (paint == Paint::None) return;
        it = cells_.emplace(block, std::make_unique<Block>()).first;
    }
    Block& b = *it->second;
    const Paint was = b.paint[std::size_t(at)];
    if (was != Paint::None) {
        --painted_count_[static_cast<std::size_t>(was)];
        --b.painted;
    }
    b.paint[std::size_t(at)] = paint;
    b.stroke[std::size_t(at)] = paint == Paint::None ? -1 : stroke;
    if (paint != Paint::None) {
        ++painted_count_[static_cast<std::size_t>(paint)];
        ++b.painted;
    }
    if (b.painted == 0) cells_.erase(it);
}

std::int64_t PaintLayer::apply(const Stroke& s, std::int32_t stroke_id) {
    const std::int32_t id = s.paint == Paint::None ? -1 : stroke_id;
    return for_each_voxel(s, [&](std::size_t i) { set(std::int64_t(i), s.paint, id); });
}

std::int64_t PaintLayer::apply(const Stroke& s, std::int32_t stroke_id,
                               std::vector<VoxelChange>& changes) {
    const std::int32_t id = s.paint == Paint::None ? -1 : stroke_id;
    return for_each_voxel(s, [&](std::size_t i) {
        const Cell old = cell(std::int64_t(i));
        if (old.paint == s.paint && old.stroke == id) return;
        changes.push_back({static_cast<std::int64_t>(i), old.paint, old.stroke});
        set(std::int64_t(i), s.paint, id);
    });
}

void PaintLayer::revert(std::span<const VoxelChange> changes) {
    for (auto c = changes.rbegin(); c != changes.rend(); ++c) set(c->index, c->paint, c->stroke);
}

void PaintLayer::apply_all(const std::vector<Stroke>& strokes) {
    for (std::size_t i = 0; i < strokes.size(); ++i)
        apply(strokes[i], static_cast<std::int32_t>(i));
}

void PaintLayer::clear() {
    cells_.clear();
    painted_count_ = {};
}

std::int64_t PaintLayer::count(Paint paint) const {
    if (paint == Paint::None) return dims_.count() - painted_count_[1] - painted_count_[2];
    return painted_count_[static_cast<std::size_t>(paint)];
}

std::int64_t PaintLayer::unpainted(const Stroke& s) const {
    std::int64_t n = 0;
    for_each_voxel(s, [&](std::size_t i) { n += cell(std::int64_t(i)).paint == Paint::None; });
    return n;
}

std::vector<std::int64_t> PaintLayer::painted() const {
    std::vector<std::int64_t> out;
    out.reserve(std::size_t(painted_count_[1] + painted_count_[2]));
    for (const auto& [block, b] : cells_)
        for (int at = 0; at < int(kBlockVoxels); ++at)
            if (b->paint[std::size_t(at)] != Paint::None) out.push_back(voxel_of(block, at));
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::int64_t> PaintLayer::painted_on_plane(int axis, std::int64_t index) const {
    std::vector<std::int64_t> out;
    const std::int64_t layer = index / kBlockEdge, within = index % kBlockEdge;
    for (const auto& [block, b] : cells_) {
        const std::int64_t along[3] = {block % blocks_[0], (block / blocks_[0]) % blocks_[1],
                                       block / (blocks_[0] * blocks_[1])};
        if (along[axis] != layer) continue;
        for (int at = 0; at < int(kBlockVoxels); ++at) {
            const std::int64_t in[3] = {at % kBlockEdge, (at / kBlockEdge) % kBlockEdge,
                                        at / (kBlockEdge * kBlockEdge)};
            if (in[axis] == within && b->paint[std::size_t(at)] != Paint::None)
                out.push_back(voxel_of(block, at));
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

SampleSet extract_samples(const Volume& volume, const FeatureSpec& spec, const PaintLayer& paint) {
    if (!(volume.dims() == paint.dims()))
        throw std::invalid_argument("extract_samples: paint layer and volume differ in size");
    const std::vector<FeatureInput> inputs = spec.inputs();
    SampleSet samples(static_cast<int>(inputs.size()));
    std::vector<float> row(inputs.size());
    const Dims& d = volume.dims();
    for (const std::int64_t i : paint.painted()) {
        const std::int64_t x = i % d.x, y = (i / d.x) % d.y, z = i / (d.x * d.y);
        extract_features(volume, inputs, x, y, z, row);
        samples.add(row, paint.at(x, y, z) == Paint::Material, paint.stroke_at(x, y, z));
    }
    return samples;
}

PaintSamples::PaintSamples(const Volume& volume, const FeatureSpec& spec)
    : volume_(&volume), inputs_(spec.inputs()) {}

PaintSamples::PaintSamples(const VoxelSource& source, const FeatureSpec& spec)
    : source_(&source), inputs_(spec.inputs()) {}

Dims PaintSamples::dims() const {
    return volume_ ? volume_->dims() : source_->layout().dims();
}

std::span<float> PaintSamples::row(std::uint32_t slot) {
    const std::size_t n = inputs_.size();
    return {row_blocks_[slot / kBlockRows].data() + (slot % kBlockRows) * n, n};
}

std::span<const float> PaintSamples::row(std::uint32_t slot) const {
    const std::size_t n = inputs_.size();
    return {row_blocks_[slot / kBlockRows].data() + (slot % kBlockRows) * n, n};
}

void PaintSamples::set(std::int64_t voxel, Paint paint, std::int32_t stroke,
                       std::vector<std::pair<std::int64_t, std::uint32_t>>& fresh) {
    const auto [it, added] = slot_of_.try_emplace(voxel, 0);
    if (added) {
        const std::size_t n = inputs_.size();
        if (free_slots_.empty()) {
            it->second = static_cast<std::uint32_t>(labels_.size());
            if (labels_.size() % kBlockRows == 0)
                row_blocks_.emplace_back().reserve(kBlockRows * n);
            row_blocks_.back().resize(row_blocks_.back().size() + n);
            labels_.push_back(0);
            groups_.push_back(0);
        } else {
            it->second = free_slots_.back();
            free_slots_.pop_back();
        }
        // A voxel's features never change; only a newly painted one needs them.
        fresh.emplace_back(voxel, it->second);
        unsorted_.emplace_back(voxel, it->second);
    }
    labels_[it->second] = paint == Paint::Material;
    groups_[it->second] = stroke;
}

void PaintSamples::extract(std::vector<std::pair<std::int64_t, std::uint32_t>>& fresh) {
    if (fresh.empty()) return;
    if (!volume_) {
        // Grouped by brick: each group's window is read once.
        const Dims d = dims();
        const auto brick = [&](std::int64_t v) {
            const std::int64_t x = v % d.x, y = (v / d.x) % d.y, z = v / (d.x * d.y);
            return std::array{z / kBrickEdge, y / kBrickEdge, x / kBrickEdge};
        };
        std::sort(fresh.begin(), fresh.end(),
                  [&](const auto& a, const auto& b) { return brick(a.first) < brick(b.first); });
        std::size_t first = 0;
        for (std::size_t i = 1; i <= fresh.size(); ++i)
            if (i == fresh.size() || brick(fresh[i].first) != brick(fresh[first].first)) {
                extract_from_windows(std::span(fresh).subspan(first, i - first));
                first = i;
            }
        return;
    }
    const Dims& d = volume_->dims();
    for (const auto& [voxel, slot] : fresh)
        extract_features(*volume_, inputs_, voxel % d.x, (voxel / d.x) % d.y, voxel / (d.x * d.y),
                         row(slot));
}

void PaintSamples::extract_from_windows(
    std::span<const std::pair<std::int64_t, std::uint32_t>> fresh) {
    const Dims d = dims();
    VoxelBox box{{d.x, d.y, d.z}, {0, 0, 0}};
    for (const auto& [voxel, slot] : fresh) {
        const std::array<std::int64_t, 3> at{voxel % d.x, (voxel / d.x) % d.y, voxel / (d.x * d.y)};
        for (int a = 0; a < 3; ++a) {
            box.lo[a] = std::min(box.lo[a], at[a]);
            box.hi[a] = std::max(box.hi[a], at[a] + 1);
        }
    }
    const Volume window = read_window(*source_, box, voxel_reach(inputs_));
    const auto& o = window.placement.origin;
    // An input of position alone (its square, sines and cosines) is the same at every voxel of a
    // plane: computed once per plane of the window, not per voxel (a large dab's sines and
    // cosines were most of its features' time). The same expression, so the same floats.
    const Dims wd = window.dims();
    const std::int64_t extent[3] = {wd.x, wd.y, wd.z};
    std::vector<std::vector<float>> along(inputs_.size());
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
        if (!inputs_[i].axis_only()) continue;
        const int a = inputs_[i].axis;
        for (std::int64_t k = 0; k < extent[a]; ++k)
            along[i].push_back(
                input_value(window, inputs_[i], a == 0 ? k : 0, a == 1 ? k : 0, a == 2 ? k : 0));
    }
    for (const auto& [voxel, slot] : fresh) {
        const std::int64_t at[3] = {voxel % d.x - o[0], (voxel / d.x) % d.y - o[1],
                                    voxel / (d.x * d.y) - o[2]};
        const std::span<float> out = row(slot);
        for (std::size_t i = 0; i < inputs_.size(); ++i)
            out[i] = along[i].empty() ? input_value(window, inputs_[i], at[0], at[1], at[2])
                                      : along[i][std::size_t(at[inputs_[i].axis])];
    }
}

void PaintSamples::remove(std::int64_t voxel) {
    const auto it = slot_of_.find(voxel);
    if (it == slot_of_.end()) return;
    free_slots_.push_back(it->second);
    slot_of_.erase(it);
    order_stale_ = true;  // rare (erasing, undo): the next hand-over sorts afresh
}

void PaintSamples::update(const PaintLayer& paint, std::span<const VoxelChange> changes) {
    if (!volume_ && !source_) throw std::logic_error("PaintSamples: no volume");
    std::vector<std::pair<std::int64_t, std::uint32_t>> fresh;
    for (const VoxelChange& c : changes) {
        const Paint now = paint.at(c.index);
        if (now == Paint::None)
            remove(c.index);
        else
            set(c.index, now, paint.stroke_at(c.index), fresh);
    }
    extract(fresh);
}

void PaintSamples::rebuild(const PaintLayer& paint) {
    if (!volume_ && !source_) throw std::logic_error("PaintSamples: no volume");
    if (!(dims() == paint.dims()))
        throw std::invalid_argument("PaintSamples: paint layer and volume differ in size");
    slot_of_.clear();
    sorted_.clear();
    unsorted_.clear();
    order_stale_ = false;
    row_blocks_.clear();
    labels_.clear();
    groups_.clear();
    free_slots_.clear();
    std::vector<std::pair<std::int64_t, std::uint32_t>> fresh;
    for (const std::int64_t i : paint.painted()) set(i, paint.at(i), paint.stroke_at(i), fresh);
    extract(fresh);
}

// The painted voxels in ascending order, kept between hand-overs: newly painted ones are sorted
// on their own and merged in (a stroke's few thousand, not every sample), and only a removal
// sorts them all again. Sorting 100 000 samples at each stroke was a third of a hand-over.
const std::vector<std::pair<std::int64_t, std::uint32_t>>& PaintSamples::ascending() const {
    if (order_stale_) {
        sorted_.assign(slot_of_.begin(), slot_of_.end());
        std::sort(sorted_.begin(), sorted_.end());
        unsorted_.clear();
        order_stale_ = false;
    } else if (!unsorted_.empty()) {
        std::sort(unsorted_.begin(), unsorted_.end());
        const auto middle = sorted_.insert(sorted_.end(), unsorted_.begin(), unsorted_.end());
        std::inplace_merge(sorted_.begin(), middle, sorted_.end());
        unsorted_.clear();
    }
    return sorted_;
}

SampleSet PaintSamples::samples(std::size_t spare_rows) const {
    const std::size_t n = inputs_.size();
    const auto& order = ascending();
    SampleSet out(static_cast<int>(n));
    out.features.reserve((order.size() + spare_rows) * n);
    out.labels.reserve(order.size() + spare_rows);
    out.groups.reserve(order.size() + spare_rows);
    for (const auto& [voxel, slot] : order) out.add(row(slot), labels_[slot] != 0, groups_[slot]);
    return out;
}

}  // namespace volpaint
