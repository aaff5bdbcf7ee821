#pragma once
// Which bricks hold a slot of the renderer's atlas, and at which level: the page table. Each
// level-0 brick of the shared BrickGrid asks for a level (or for nothing: empty); a brick shown at
// level k shares the slot of the level-k brick covering it. Slots are reused least recently used
// first; when the bricks asked for do not fit, every brick is shown one level coarser until they
// do (GigaVoxels' and Tuvok's page tables, without their GPU-side requests: here the CPU knows
// which bricks can show anything from the network's occupancy bounds).
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "common/volume/brick_grid.h"

namespace volpaint {

inline constexpr int kNoBrick = -1;  // a level-0 brick that shows nothing: not resident

struct BrickUpload {
    BrickKey key;  // the brick at its level
    int slot = 0;
};

class BrickResidency {
  public:
    // `level0`: the volume's grid; `slots`: atlas slots along x, y, z; `levels`: how many
    // levels bricks may be shown at (level 0 .. levels - 1).
    BrickResidency(Dims level0, std::array<int, 3> slots, int levels);

    int slot_count() const { return slots_[0] * slots_[1] * slots_[2]; }
    const std::array<int, 3>& slots() const { return slots_; }
    std::array<int, 3> slot_position(int slot) const;
    const BrickGrid& grid() const { return grid_; }
    int levels() const { return levels_; }

    // `wanted[b]`: the level level-0 brick b (BrickGrid::linear) asks for, or kNoBrick. Returns the
    // bricks to upload into their slots; afterwards the page table maps every wanted brick.
    std::vector<BrickUpload> update(const std::vector<int>& wanted);
    // The levels update(wanted) shows: clamped to the levels, and coarser everywhere until the
    // bricks fit the atlas. What a streamed source is asked for, so nothing that would not fit
    // is fetched.
    std::vector<int> fit(const std::vector<int>& wanted) const;
    // Per level-0 brick: slot x, y, z and level + 1 (0: empty), what the shader's usampler3D reads.
    const std::vector<std::uint16_t>& page_table() const { return pages_; }
    // The level each level-0 brick is shown at now (kNoBrick: empty).
    const std::vector<int>& shown() const { return shown_; }
    int evictions() const { return evictions_; }
    // Every filled slot and the brick it holds.
    std::vector<BrickUpload> resident() const;
    // Drops every slot's content (the textures were made anew).
    void clear();

  private:
    struct Slot {
        bool used = false;
        BrickKey key;
        std::uint64_t last_use = 0;
    };
    using KeyOrder = std::array<std::int64_t, 4>;  // level, x, y, z: a map key
    static KeyOrder order_of(const BrickKey& key);
    int find(const BrickKey& key) const;
    std::vector<BrickKey> keys_for(const std::vector<int>& levels) const;
    int key_count(const std::vector<int>& levels) const;

    BrickGrid grid_;
    std::array<int, 3> slots_;
    int levels_;
    std::vector<Slot> slot_;
    std::map<KeyOrder, int> slot_of_;  // the filled slots by the brick they hold
    std::vector<std::uint16_t> pages_;
    std::vector<int> shown_;
    std::uint64_t clock_ = 0;
    int evictions_ = 0;
};

}  // namespace volpaint
