#pragma once
// The bricked path beside the whole-volume textures (after GigaVoxels, Tuvok and VTK's block
// mappers): bricks of the shared BrickGrid, each with its apron (brick_texels.h), in fixed-size
// atlas 3-D textures (one per packed tap texture, one per baked material, all with the same
// slots) and an integer page table texture mapping each level-0 brick to its slot and level
// (components/brick_pages.h). Only bricks the occupancy bounds mark are resident; a brick far
// from the camera is shown coarser while the view moves, every brick at level 0 at rest when the
// atlas holds them (brick_residency.h). Bricks are read from a VoxelSource at their level
// (brick_levels.h); baked materials are classified and packed per layer of bricks.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/volume/voxel_source.h"
#include "renderer/brick_residency.h"
#include "renderer/gl_handle.h"
#include "renderer/occupancy.h"
#include "renderer/render_scene.h"
#include "renderer/streamed_source.h"
#include "renderer/volume_textures.h"

namespace volpaint {

// --bricks: Auto bricks a volume only where whole textures would not fit (the texture budget or
// GL_MAX_3D_TEXTURE_SIZE), so scenes that fit keep the whole-texture path.
enum class BrickMode { Auto, On, Off };

// Atlas slots along x, y and z for `bytes_per_slot` within `budget`, at most `max_texels` per
// axis: the fewest that hold all `bricks` where the budget allows, else the most it allows.
std::array<int, 3> atlas_slots(std::size_t budget, std::size_t bytes_per_slot, int max_texels,
                               std::int64_t bricks);
// Levels a volume is shown at: down to one brick across its widest axis.
int level_count(const Dims& dims);

class BrickedVolume;
// For the log: "bricks: 412 of 512 resident, atlas 8 x 8 x 8 slots of 66^3 texels".
std::string brick_summary(const BrickedVolume& bricks);

class BrickedVolume {
  public:
    // `taps`: packed tap atlases; `baked`: baked atlases of `format`. `volume` is the source's
    // level `volume_level`, held whole; where that is above 0 the source is a StreamedSource
    // (renderer/streamed_source.h) and finer bricks are shown as they arrive.
    BrickedVolume(const GlFunctions& gl, std::shared_ptr<const VoxelSource> source,
                  std::shared_ptr<const Volume> volume, int volume_level, const FeatureSpec& spec,
                  int taps, int baked, TexelFormat format, ValueRange range, std::size_t budget,
                  int max_texels);

    // Whether this atlas is the one a scene with these textures and limits gets.
    bool fits(int taps, int baked, TexelFormat format, std::size_t budget, int max_texels) const;
    // Bytes of one slot in every atlas.
    static std::size_t slot_bytes(int taps, int baked, TexelFormat format);
    // The scene's baked materials in order; a changed one is re-baked in every resident slot.
    void set_baked(const std::vector<const Material*>& materials);
    // Bound of each baked material where it may show, for residency (mark_live through its
    // network, or its probabilities' maxima).
    void mark_baked_bounds(const BrickBounds& bounds, OccupancyMask& mask) const;
    // Makes the level-0 bricks under `mask` resident at `wanted_levels[brick]` (or coarser where
    // the atlas is full), uploading what is new and re-baking changed materials.
    void make_resident(const BrickBounds& bounds, const OccupancyMask& mask,
                       const std::vector<int>& wanted_levels);
    // What the march may sample: `exact` (the occupancy after baking) where every brick under an
    // occupancy brick shows at level 0, `bound` where one shows coarser, nothing where none is
    // resident: the page table's empty bricks are skipped like empty occupancy bricks.
    OccupancyMask shown_mask(const BrickBounds& bounds, const OccupancyMask& exact,
                             const OccupancyMask& bound) const;
    // The baked materials' occupancy from what was baked at level 0 (mark_baked's input).
    const std::vector<CellMaxima>& baked_maxima() const { return maxima_; }

    // Streamed: whether bricks came since the last make_resident (then a frame makes them
    // resident). Never waits.
    bool news() const;
    // Streamed: the finest level any brick shows at now (0 when not streamed).
    int finest_shown() const;

    void bind(int first_baked_unit, int pages_unit) const;
    const BrickResidency& residency() const { return residency_; }
    int uploads() const { return uploads_; }

  private:
    std::vector<int> wanted_per_brick(const BrickBounds& bounds, const OccupancyMask& mask,
                                      const std::vector<int>& wanted_levels) const;
    std::vector<int> streamed_levels(std::vector<int> levels);
    CellMaxima level0_maxima() const;
    std::int64_t feature_reach() const;  // voxels a feature reads around its own
    void upload_taps(const BrickUpload& u);
    void bake_bricks(int level, const std::vector<BrickUpload>& bricks,
                     const std::vector<std::size_t>& materials);
    void bake_layer(int level, std::int64_t layer, const std::vector<BrickUpload>& bricks,
                    const std::vector<std::size_t>& materials);
    const Volume& level_volume(int level);
    void upload_slot(const GlTexture& atlas, int slot, GLenum type, const void* texels) const;
    void upload_pages() const;

    const GlFunctions& gl_;
    std::shared_ptr<const VoxelSource> source_;
    std::shared_ptr<const Volume> volume_;
    int volume_level_;
    const StreamedSource* streamed_ = nullptr;  // source_, where it streams
    std::uint64_t arrivals_seen_ = 0;
    std::vector<int> last_want_;  // streamed: the levels the residency was last updated to
    FeatureSpec spec_;
    int taps_;
    TexelFormat format_;
    ValueRange range_;
    BrickResidency residency_;
    std::vector<GlTexture> tap_atlases_;
    struct BakedAtlas {
        GlTexture texture;
        const Material* material = nullptr;
        std::shared_ptr<const WeightSet> weights;
        std::shared_ptr<const std::vector<float>> probability;
        bool dirty = true;
    };
    std::vector<BakedAtlas> baked_;
    std::vector<CellMaxima> maxima_;
    std::vector<std::optional<Volume>> coarse_;  // level k >= 1, read when first shown
    GlTexture pages_;
    BakedTexels texels_;
    int uploads_ = 0;
};

}  // namespace volpaint
