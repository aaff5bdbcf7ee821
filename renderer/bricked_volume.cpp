#include "renderer/bricked_volume.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "common/classify/classify.h"
#include "common/features/features.h"
#include "common/volume/volume_window.h"
#include "renderer/brick_levels.h"
#include "renderer/brick_texels.h"

namespace volpaint {

namespace {
GLenum texel_type(TexelFormat f) {
    return f == TexelFormat::Rgba16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE;
}

GlTexture allocate_atlas(const GlFunctions& gl, const std::array<int, 3>& slots, TexelFormat f) {
    GlTexture t = make_texture(gl);
    gl.BindTexture(GL_TEXTURE_3D, t.id());
    gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (const GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        gl.TexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
    gl.TexImage3D(GL_TEXTURE_3D, 0, f == TexelFormat::Rgba16 ? GL_RGBA16 : GL_RGBA8,
                  slots[0] * kSlotSide, slots[1] * kSlotSide, slots[2] * kSlotSide, 0, GL_RGBA,
                  texel_type(f), nullptr);
    return t;
}

// The planes [z0, z1) of a box cut from full planes of a level (x fastest).
std::vector<float> crop(const std::vector<float>& planes, std::int64_t plane_z0, const Dims& level,
                        const VoxelBox& box) {
    std::vector<float> out;
    out.reserve(std::size_t(box.count()));
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
        for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y) {
            const float* row =
                planes.data() + std::size_t(((z - plane_z0) * level.y + y) * level.x);
            out.insert(out.end(), row + box.lo[0], row + box.hi[0]);
        }
    return out;
}

// The voxels of `box` cut from values of `from` (x fastest), box inside from.
std::vector<float> crop_box(const std::vector<float>& values, const VoxelBox& from,
                            const VoxelBox& box) {
    const std::int64_t fx = from.hi[0] - from.lo[0], fy = from.hi[1] - from.lo[1];
    std::vector<float> out;
    out.reserve(std::size_t(box.count()));
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
        for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y) {
            const float* row =
                values.data() +
                std::size_t(((z - from.lo[2]) * fy + (y - from.lo[1])) * fx - from.lo[0]);
            out.insert(out.end(), row + box.lo[0], row + box.hi[0]);
        }
    return out;
}

Dims box_dims(const VoxelBox& b) {
    return {b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]};
}

// Calls f(b) for each level-0 brick (BrickGrid::linear) under occupancy brick (x, y, z).
template <class F>
void for_each_brick_under(const BrickGrid& grid, const OccupancyGrid& og, int x, int y, int z,
                          F f) {
    const Dims d = grid.dims();
    const auto lo = grid.brick_of(std::int64_t(x) * og.size.x, std::int64_t(y) * og.size.y,
                                  std::int64_t(z) * og.size.z);
    const auto hi = grid.brick_of(std::min(d.x, std::int64_t(x + 1) * og.size.x) - 1,
                                  std::min(d.y, std::int64_t(y + 1) * og.size.y) - 1,
                                  std::min(d.z, std::int64_t(z + 1) * og.size.z) - 1);
    for (std::int64_t bz = lo[2]; bz <= hi[2]; ++bz)
        for (std::int64_t by = lo[1]; by <= hi[1]; ++by)
            for (std::int64_t bx = lo[0]; bx <= hi[0]; ++bx)
                f(std::size_t(grid.linear({bx, by, bz})));
}

// What a slot of level-0 brick `b` shown at `level` is read from: the level-k brick covering
// it, with its apron and reach.
VoxelBox slot_region_at(const SourceLayout& layout, const BrickGrid& grid, std::int64_t b,
                        int level) {
    const auto i = grid.unlinear(b);
    const Dims d = level_dims(layout, level);
    return slot_region(BrickGrid(d).box({i[0] >> level, i[1] >> level, i[2] >> level}), d);
}
}  // namespace

std::array<int, 3> atlas_slots(std::size_t budget, std::size_t bytes_per_slot, int max_texels,
                               std::int64_t bricks) {
    const std::int64_t per_axis = std::max(1, max_texels / kSlotSide);
    const std::int64_t n = std::int64_t(budget / std::max<std::size_t>(1, bytes_per_slot));
    // The fewest slots that hold every brick, if the budget allows them; else the most it
    // allows. Among equals, the most cubic box (the smallest largest side).
    std::array<int, 3> best{0, 0, 0};
    std::int64_t best_count = 0, best_side = 0;
    const auto better = [&](std::int64_t count, std::int64_t side) {
        const bool holds = count >= bricks, held = best_count >= bricks;
        if (holds != held) return holds;
        if (count != best_count) return holds ? count < best_count : count > best_count;
        return side < best_side;
    };
    for (std::int64_t x = 1; x <= std::min(per_axis, n); ++x)
        for (std::int64_t y = 1; y <= std::min(per_axis, n / x); ++y) {
            const std::int64_t most = std::min(per_axis, n / (x * y));
            const std::int64_t enough = (bricks + x * y - 1) / (x * y);
            for (const std::int64_t z : {std::min(most, enough), most}) {
                if (z < 1) continue;
                const std::int64_t count = x * y * z, side = std::max({x, y, z});
                if (better(count, side)) {
                    best = {int(x), int(y), int(z)};
                    best_count = count;
                    best_side = side;
                }
            }
        }
    return best;
}

std::size_t BrickedVolume::slot_bytes(int taps, int baked, TexelFormat f) {
    const std::size_t texels = std::size_t(kSlotSide) * kSlotSide * kSlotSide;
    return texels * (std::size_t(taps) * 8 + std::size_t(baked) * texel_bytes(f));
}

bool BrickedVolume::fits(int taps, int baked, TexelFormat format, std::size_t budget,
                         int max_texels) const {
    return taps == taps_ && baked == int(baked_.size()) && format == format_ &&
           atlas_slots(budget, slot_bytes(taps, baked, format), max_texels,
                       residency_.grid().brick_count()) == residency_.slots();
}

std::string brick_summary(const BrickedVolume& b) {
    const BrickResidency& r = b.residency();
    const auto s = r.slots();
    std::map<int, int> slots_at;  // level -> resident slots
    for (const BrickUpload& u : r.resident()) ++slots_at[u.key.level];
    std::string levels;
    for (const auto& [level, n] : slots_at)
        levels +=
            (levels.empty() ? "" : ", ") + std::to_string(n) + " at level " + std::to_string(level);
    std::map<int, int> shown_at;  // level -> level-0 bricks shown there
    for (const int l : r.shown())
        if (l != kNoBrick) ++shown_at[l];
    levels += "; level-0 bricks shown:";
    for (const auto& [level, n] : shown_at) {
        levels += ' ';
        levels += std::to_string(n);
        levels += " at level ";
        levels += std::to_string(level);
    }
    return "bricks: " + std::to_string(r.resident().size()) + " of " +
           std::to_string(r.grid().brick_count()) + " resident (" + levels + "), atlas " +
           std::to_string(s[0]) + " x " + std::to_string(s[1]) + " x " + std::to_string(s[2]) +
           " slots of " + std::to_string(kSlotSide) + "^3 texels";
}

int level_count(const Dims& d) {
    int levels = 1;
    for (std::int64_t widest = std::max({d.x, d.y, d.z}); widest > kBrickEdge;
         widest = (widest + 1) / 2)
        ++levels;
    return levels;
}

BrickedVolume::BrickedVolume(const GlFunctions& gl, std::shared_ptr<const VoxelSource> source,
                             std::shared_ptr<const Volume> volume, int volume_level,
                             const FeatureSpec& spec, int taps, int baked, TexelFormat format,
                             ValueRange range, std::size_t budget, int max_texels)
    : gl_(gl),
      source_(std::move(source)),
      volume_(std::move(volume)),
      volume_level_(volume_level),
      streamed_(volume_level > 0 ? dynamic_cast<const StreamedSource*>(source_.get()) : nullptr),
      spec_(spec),
      taps_(taps),
      format_(format),
      range_(range),
      residency_(source_->layout().dims(),
                 atlas_slots(budget, slot_bytes(taps, baked, format), max_texels,
                             BrickGrid(source_->layout().dims()).brick_count()),
                 level_count(source_->layout().dims())) {
    for (int t = 0; t < taps; ++t)
        tap_atlases_.push_back(allocate_atlas(gl_, residency_.slots(), TexelFormat::Rgba16));
    for (int b = 0; b < baked; ++b) {
        baked_.emplace_back();
        baked_.back().texture = allocate_atlas(gl_, residency_.slots(), format);
        maxima_.push_back(level0_maxima());
    }
    if (volume_level_ > 0 && !streamed_)
        throw std::invalid_argument("bricks: " + source_->name() + " is held only from level " +
                                    std::to_string(volume_level_) + " but streams no finer level");
    coarse_.resize(std::size_t(residency_.levels()));
    pages_ = make_texture(gl_);
    gl_.BindTexture(GL_TEXTURE_3D, pages_.id());
    gl_.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    upload_pages();
}

// Streamed, baked materials never show at level 0 (streamed_levels): no maxima to gather, and
// none to allocate (a 2048^3 grid's would be 512^3 floats).
std::int64_t BrickedVolume::feature_reach() const {
    return voxel_reach(spec_.inputs());
}

CellMaxima BrickedVolume::level0_maxima() const {
    return streamed_ ? CellMaxima() : CellMaxima(source_->layout().dims());
}

void BrickedVolume::set_baked(const std::vector<const Material*>& materials) {
    for (std::size_t b = 0; b < baked_.size() && b < materials.size(); ++b) {
        BakedAtlas& a = baked_[b];
        const Material& m = *materials[b];
        const bool same_weights =
            a.weights == m.weights || (a.weights && m.weights && *a.weights == *m.weights);
        if (!same_weights || a.probability != m.probability || !a.material) {
            a.dirty = true;
            maxima_[b] = level0_maxima();
        }
        a.material = &m;
        a.weights = m.weights;
        a.probability = m.probability;
    }
}

void BrickedVolume::mark_baked_bounds(const BrickBounds& bounds, OccupancyMask& mask) const {
    for (const BakedAtlas& a : baked_) {
        if (a.weights) {
            mark_live(bounds, spec_, *a.weights, a.material->style, mask);
        } else if (a.probability) {
            CellMaxima m(volume_->dims());
            m.add_planes(0, volume_->dims().z, a.probability->data());
            mark_baked(bounds.grid, m, a.material->style, mask);
        }
    }
}

// Levels finer than the one held whole are never read whole: a streamed scene bakes only at the
// held level and coarser (streamed_levels).
const Volume& BrickedVolume::level_volume(int level) {
    if (level == volume_level_) return *volume_;
    auto& v = coarse_[std::size_t(level)];
    if (!v) v = read_level_volume(*source_, level);
    return *v;
}

void BrickedVolume::upload_slot(const GlTexture& atlas, int slot, GLenum type,
                                const void* texels) const {
    const auto at = residency_.slot_position(slot);
    gl_.BindTexture(GL_TEXTURE_3D, atlas.id());
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_.TexSubImage3D(GL_TEXTURE_3D, 0, at[0] * kSlotSide, at[1] * kSlotSide, at[2] * kSlotSide,
                      kSlotSide, kSlotSide, kSlotSide, GL_RGBA, type, texels);
}

// The page table as the shader reads it: per level-0 brick, atlas texel = voxel * scale + offset,
// the voxel in level-0 units (components/brick_pages.h). A brick at level k sits in the
// slot of the level-k brick covering it, whose voxels are 2^k level-0 voxels wide.
void BrickedVolume::upload_pages() const {
    const BrickGrid& grid = residency_.grid();
    const auto& pages = residency_.page_table();
    std::vector<float> texels(pages.size(), 0.0f);
    for (std::int64_t b = 0; b < grid.brick_count(); ++b) {
        const std::size_t i = std::size_t(b) * 4;
        if (pages[i + 3] == 0) continue;
        const int level = pages[i + 3] - 1;
        const auto index = grid.unlinear(b);
        const float per_voxel = 1.0f / float(1 << level);
        for (int a = 0; a < 3; ++a) {
            const float origin = float((index[std::size_t(a)] >> level) * kBrickEdge);
            texels[i + std::size_t(a)] =
                float(pages[i + std::size_t(a)]) * kSlotSide + kApron - origin;
        }
        texels[i + 3] = per_voxel;
    }
    const auto c = grid.counts();
    gl_.BindTexture(GL_TEXTURE_3D, pages_.id());
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA32F, GLsizei(c[0]), GLsizei(c[1]), GLsizei(c[2]), 0,
                   GL_RGBA, GL_FLOAT, texels.data());
}

void BrickedVolume::upload_taps(const BrickUpload& u) {
    if (tap_atlases_.empty()) return;
    const Dims level = level_dims(source_->layout(), u.key.level);
    const VoxelBox brick = BrickGrid(level).box(u.key.index);
    const VoxelBox region = slot_region(brick, level);
    const std::vector<float> values = read_values(*source_, u.key.level, region);
    for (int t = 0; t < taps_; ++t)
        upload_slot(tap_atlases_[std::size_t(t)], u.slot, GL_UNSIGNED_SHORT,
                    slot_taps(values, region, level, brick, t, range_).data());
}

// Classifies the planes a layer of bricks (one z index at one level) reads, once for all its
// bricks, and packs each brick's slot from them.
// Streamed, below the held level: each brick classified on a window of its level, its slot's
// region and the features' reach around it, placed in the level's grid (so positions and the
// faces' clamping are the whole level's: common/volume/volume_window.h).
void BrickedVolume::bake_bricks(int level, const std::vector<BrickUpload>& bricks,
                                const std::vector<std::size_t>& materials) {
    const SourceLayout& layout = source_->layout();
    const Dims d = level_dims(layout, level);
    const float f = float(std::int64_t(1) << level);
    const Spacing s{layout.spacing.x * f, layout.spacing.y * f, layout.spacing.z * f};
    for (const BrickUpload& u : bricks) {
        const VoxelBox brick = BrickGrid(d).box(u.key.index);
        const VoxelBox region = slot_region(brick, d);
        const VoxelBox window = grown_box(region, feature_reach(), d);
        Volume w(box_dims(window), layout.channels, s, layout.type, layout.map);
        source_->read(level, window, w.stored());
        w.placement = {window.lo, d};
        std::vector<float> planes(std::size_t(window.count()));
        for (const std::size_t m : materials) {
            BakedAtlas& a = baked_[m];
            if (a.weights)
                classify_planes(w, spec_, *a.weights, 0, w.dims().z, planes);
            else
                std::fill(planes.begin(), planes.end(), 0.0f);
            const void* texels =
                texels_.pack_box(box_dims(region), s, crop_box(planes, window, region), format_);
            upload_slot(a.texture, u.slot, texel_type(format_),
                        cut_slot(texels, region, d, brick, format_).data());
        }
    }
}

void BrickedVolume::bake_layer(int level, std::int64_t layer,
                               const std::vector<BrickUpload>& bricks,
                               const std::vector<std::size_t>& materials) {
    if (level < volume_level_) return bake_bricks(level, bricks, materials);
    const Volume& v = level_volume(level);
    const Dims d = v.dims();
    const BrickGrid grid(d);
    const VoxelBox first = slot_region(grid.box({0, 0, layer}), d);
    const std::int64_t z0 = first.lo[2], z1 = first.hi[2], plane = d.x * d.y;
    std::vector<float> planes(std::size_t((z1 - z0) * plane));
    for (const std::size_t m : materials) {
        BakedAtlas& a = baked_[m];
        if (a.weights) {
            classify_planes(v, spec_, *a.weights, z0, z1, planes);
        } else if (a.probability) {
            const Dims d0 = volume_->dims();
            const std::int64_t f = std::int64_t(1) << level;  // coarse: the level-0 voxel nearest
            for (std::int64_t z = z0; z < z1; ++z)
                for (std::int64_t y = 0; y < d.y; ++y)
                    for (std::int64_t x = 0; x < d.x; ++x)
                        planes[std::size_t(((z - z0) * d.y + y) * d.x + x)] =
                            (*a.probability)[std::size_t(
                                (std::min(z * f, d0.z - 1) * d0.y + std::min(y * f, d0.y - 1)) *
                                    d0.x +
                                std::min(x * f, d0.x - 1))];
        } else {
            std::fill(planes.begin(), planes.end(), 0.0f);
        }
        if (level == 0 && !streamed_) maxima_[m].add_planes(z0, z1, planes.data());
        for (const BrickUpload& u : bricks) {
            const VoxelBox brick = grid.box(u.key.index);
            const VoxelBox region = slot_region(brick, d);
            const void* texels = texels_.pack_box(box_dims(region), v.spacing(),
                                                  crop(planes, z0, d, region), format_);
            upload_slot(a.texture, u.slot, texel_type(format_),
                        cut_slot(texels, region, d, brick, format_).data());
        }
    }
}

// Per level-0 brick, the level `wanted_levels` asks for where `mask` marks an occupancy brick
// over it, else kNoBrick.
std::vector<int> BrickedVolume::wanted_per_brick(const BrickBounds& bounds,
                                                 const OccupancyMask& mask,
                                                 const std::vector<int>& wanted_levels) const {
    const BrickGrid& grid = residency_.grid();
    const OccupancyGrid& og = bounds.grid;
    std::vector<int> want(std::size_t(grid.brick_count()), kNoBrick);
    for (int z = 0; z < og.count.z; ++z)
        for (int y = 0; y < og.count.y; ++y)
            for (int x = 0; x < og.count.x; ++x) {
                const int i = og.index(x, y, z);
                if (!(mask[std::size_t(i) / 32] >> (i % 32) & 1u)) continue;
                for_each_brick_under(grid, og, x, y, z,
                                     [&](std::size_t b) { want[b] = wanted_levels[b]; });
            }
    return want;
}

// Streamed: the levels the atlas holds (BrickResidency::fit), each made coarser until its slot's
// voxels are held; what was missing on the way is asked for, coarsest first, so a brick refines
// level by level as they come. Below the held level a baked material is classified on a window
// of its brick (bake_bricks), which reaches feature_reach() further.
std::vector<int> BrickedVolume::streamed_levels(std::vector<int> levels) {
    levels = residency_.fit(levels);
    arrivals_seen_ = streamed_->arrivals();
    const int held = streamed_->held_level();
    const SourceLayout& layout = source_->layout();
    const BrickGrid& grid = residency_.grid();
    std::map<std::array<std::int64_t, 4>, bool> checked;  // level, brick at level -> held
    std::set<std::array<std::int64_t, 4>> asked;
    std::vector<BrickKey> fetch, keep;  // keep: held, and read by this update's uploads
    for (std::int64_t b = 0; b < grid.brick_count(); ++b) {
        int& level = levels[std::size_t(b)];
        if (level == kNoBrick) continue;
        for (; level < held; ++level) {
            const auto i = grid.unlinear(b);
            const auto [it, fresh] =
                checked.try_emplace({level, i[0] >> level, i[1] >> level, i[2] >> level}, false);
            if (fresh) {
                it->second = true;
                VoxelBox region = slot_region_at(layout, grid, b, level);
                if (!baked_.empty())  // classified on a window (bake_bricks)
                    region = grown_box(region, feature_reach(), level_dims(layout, level));
                std::vector<BrickKey> held_here;
                for (const BrickKey& k : bricks_under(layout, level, region)) {
                    const bool fresh_key =
                        asked.insert({k.level, k.index[0], k.index[1], k.index[2]}).second;
                    if (streamed_->holds(level,
                                         BrickGrid(level_dims(layout, level)).box(k.index))) {
                        if (fresh_key) held_here.push_back(k);
                        continue;
                    }
                    it->second = false;
                    if (fresh_key) fetch.push_back(k);
                }
                keep.insert(keep.end(), held_here.begin(), held_here.end());
            }
            if (it->second) break;
        }
    }
    std::stable_sort(fetch.begin(), fetch.end(),
                     [](const BrickKey& a, const BrickKey& b) { return a.level > b.level; });
    // The held ones last: they are sent for nothing, but named they stay held (a bounded
    // store drops what its list does not name).
    fetch.insert(fetch.end(), keep.begin(), keep.end());
    streamed_->want(std::move(fetch));
    return levels;
}

bool BrickedVolume::news() const {
    return streamed_ && streamed_->arrivals() != arrivals_seen_;
}

int BrickedVolume::finest_shown() const {
    if (!streamed_) return 0;
    int finest = residency_.levels();
    for (const int l : residency_.shown())
        if (l != kNoBrick) finest = std::min(finest, l);
    return finest == residency_.levels() ? 0 : finest;
}

void BrickedVolume::make_resident(const BrickBounds& bounds, const OccupancyMask& mask,
                                  const std::vector<int>& wanted_levels) {
    std::vector<int> want = wanted_per_brick(bounds, mask, wanted_levels);
    if (streamed_) want = streamed_levels(std::move(want));
    // Streamed, a moving view asks anew every frame, mostly for what is shown already.
    const bool dirty_baked =
        std::any_of(baked_.begin(), baked_.end(), [](const BakedAtlas& a) { return a.dirty; });
    if (streamed_ && want == last_want_ && !dirty_baked) return;
    if (streamed_) last_want_ = want;
    const std::vector<BrickUpload> fresh = residency_.update(want);
    for (const BrickUpload& u : fresh) upload_taps(u);
    // Per layer of bricks: the new bricks of every material, and every resident brick of a
    // material that changed.
    std::vector<std::size_t> all, dirty;
    for (std::size_t m = 0; m < baked_.size(); ++m) {
        all.push_back(m);
        if (baked_[m].dirty) dirty.push_back(m);
    }
    std::map<std::pair<int, std::int64_t>, std::vector<BrickUpload>> fresh_layers, all_layers;
    for (const BrickUpload& u : fresh) fresh_layers[{u.key.level, u.key.index[2]}].push_back(u);
    if (!dirty.empty())
        for (const BrickUpload& u : residency_.resident())
            all_layers[{u.key.level, u.key.index[2]}].push_back(u);
    for (const auto& [layer, bricks] : all_layers)
        bake_layer(layer.first, layer.second, bricks, dirty);
    std::vector<std::size_t> clean;
    for (const std::size_t m : all)
        if (!baked_[m].dirty) clean.push_back(m);
    if (!clean.empty())
        for (const auto& [layer, bricks] : fresh_layers)
            bake_layer(layer.first, layer.second, bricks, clean);
    for (BakedAtlas& a : baked_) a.dirty = false;
    uploads_ += int(fresh.size());
    upload_pages();
}

OccupancyMask BrickedVolume::shown_mask(const BrickBounds& bounds, const OccupancyMask& exact,
                                        const OccupancyMask& bound) const {
    const BrickGrid& grid = residency_.grid();
    const OccupancyGrid& og = bounds.grid;
    const std::vector<int>& shown = residency_.shown();
    OccupancyMask out = empty_mask();
    for (int z = 0; z < og.count.z; ++z)
        for (int y = 0; y < og.count.y; ++y)
            for (int x = 0; x < og.count.x; ++x) {
                const int i = og.index(x, y, z);
                bool any = false, coarse = false;
                for_each_brick_under(grid, og, x, y, z, [&](std::size_t b) {
                    any = any || shown[b] != kNoBrick;
                    coarse = coarse || shown[b] > 0;
                });
                // Streamed, nothing is baked whole at level 0: the bound everywhere.
                const OccupancyMask& from = coarse || streamed_ ? bound : exact;
                if (any && (from[std::size_t(i) / 32] >> (i % 32) & 1u))
                    out[std::size_t(i) / 32] |= 1u << (i % 32);
            }
    return out;
}

void BrickedVolume::bind(int first_baked_unit, int pages_unit) const {
    for (std::size_t t = 0; t < tap_atlases_.size(); ++t) {
        gl_.ActiveTexture(GL_TEXTURE0 + GLenum(t));
        gl_.BindTexture(GL_TEXTURE_3D, tap_atlases_[t].id());
    }
    for (std::size_t b = 0; b < baked_.size(); ++b) {
        gl_.ActiveTexture(GL_TEXTURE0 + GLenum(first_baked_unit) + GLenum(b));
        gl_.BindTexture(GL_TEXTURE_3D, baked_[b].texture.id());
    }
    gl_.ActiveTexture(GL_TEXTURE0 + GLenum(pages_unit));
    gl_.BindTexture(GL_TEXTURE_3D, pages_.id());
    gl_.ActiveTexture(GL_TEXTURE0);
}

}  // namespace volpaint
