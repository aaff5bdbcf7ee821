#pragma once
// The texels of one atlas slot: a brick of the shared BrickGrid with an apron of texels around
// it, so that trilinear filtering at any point of the brick reads only its own slot. The packed
// tap textures (tap_layout.h) carry their offsets inside each texel, and a baked texel its normal,
// so one texel of apron is all the filter needs; what the taps and the normal reach beyond the
// apron is read from the region around the brick when the slot is packed. Texels outside the
// volume repeat its face texels, as CLAMP_TO_EDGE does for a whole-volume texture, so a slot
// holds exactly the texels the whole texture has there.
#include <cstdint>
#include <vector>

#include "common/volume/brick_grid.h"
#include "renderer/volume_textures.h"

namespace volpaint {

inline constexpr int kApron = 1;                           // texels around a brick in its slot
inline constexpr int kSlotSide = kBrickEdge + 2 * kApron;  // texels per slot along each axis
// Voxels beyond the apron a slot's texels read: taps reach 2 (tap_layout.h); a baked normal
// 2 (the [1 2 1] smoothing and the central difference, one each).
inline constexpr int kSlotReach = 2;

// The voxels a slot is packed from: the brick, its apron and the reach, cut by the level's faces.
VoxelBox slot_region(const VoxelBox& brick, const Dims& level);

// Texels of packed tap texture `texture` for `brick`, from `values` of `region` (slot_region).
std::vector<std::uint16_t> slot_taps(const std::vector<float>& values, const VoxelBox& region,
                                     const Dims& level, const VoxelBox& brick, int texture,
                                     ValueRange range);

// The slot of `brick` cut from texels of every voxel of `region` (BakedTexels::pack_box).
std::vector<std::uint8_t> cut_slot(const void* texels, const VoxelBox& region, const Dims& level,
                                   const VoxelBox& brick, TexelFormat format);

}  // namespace volpaint
