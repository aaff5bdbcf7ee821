#pragma once
// Texel data for the renderer's 3-D textures, built on the CPU once per scene: packed scalar taps
// (see tap_layout.h) and colour volumes (RGBA16, or RGBA8 holding 8-bit stored voxels exactly),
// and baked materials (probability in alpha,
// its gradient direction in rgb, so one fetch gives both opacity and shading normal). Everything
// is packed slab by slab of z planes and handed on as it is made: a 512^3 volume's textures are
// gigabytes, and holding them twice (here and in the driver) is what the memory budget forbids.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "common/volume/volume.h"
#include "renderer/occupancy.h"

namespace volpaint {

struct ValueRange {
    float lo = 0, hi = 1;
    float width() const { return hi > lo ? hi - lo : 1.0f; }
};

// RGBA texels of 16 or 8 bits per channel. On llvmpipe an RGBA16 fetch is cheaper than an RGBA8
// one; RGBA8 halves the memory where a scene does not fit the texture budget otherwise.
enum class TexelFormat { Rgba16, Rgba8 };
std::size_t texel_bytes(TexelFormat format);

// Receives planes [z0, z1) of a texture, RGBA, x fastest, in the format asked for.
using SlabSink = std::function<void(std::int64_t z0, std::int64_t z1, const void* texels)>;

// Planes per slab for a plane of `plane_voxels`, so that a slab's working buffers
// (`bytes_per_voxel` of them per voxel) stay within a fixed budget; at least one plane.
std::int64_t planes_per_slab(std::int64_t plane_voxels, std::size_t bytes_per_voxel);

// Where the stored type is 8-bit (uint8, int8, rgb24) under an increasing map, the range over
// which a unorm8 texel holds each stored value exactly: the type's whole range, mapped. None for
// other stored types.
std::optional<ValueRange> exact_byte_range(const Volume& volume);

// Texture `texture` of the packed scalar taps: four values per voxel, as unorm16 over `range`,
// or (Rgba8, for volumes with an exact_byte_range, which is then the range the shader decodes
// with) the stored bytes themselves.
void pack_scalar_taps(const Volume& volume, int texture, ValueRange range, TexelFormat format,
                      const SlabSink& sink);
// The colour volume (alpha unused), in the same two ways.
void pack_colour(const Volume& volume, ValueRange range, TexelFormat format, const SlabSink& sink);

// Fills `out` with the probabilities of planes [z0, z1), x fastest.
using ProbabilityPlanes =
    std::function<void(std::int64_t z0, std::int64_t z1, std::span<float> out)>;

// A baked material: rgb = 0.5 + 0.5 * n, n the probability gradient's direction scaled down to
// zero where the probability is flat; a = probability. Holds its slab buffers between calls: the
// live material is re-packed at every weight version, and fresh allocations (zeroed, then
// page-faulted in) cost this VM more than the packing itself.
class BakedTexels {
  public:
    // Packs every plane into `sink`, slab by slab (`slab_planes` planes each; 0: as many as
    // the working-buffer budget allows); returns the probability's cell maxima.
    CellMaxima pack(const Volume& volume, const ProbabilityPlanes& probability, TexelFormat format,
                    const SlabSink& sink, std::int64_t slab_planes = 0);
    // The texels of every voxel of a box of probabilities (x fastest), its faces clamped as the
    // volume's are; valid two voxels in from a face the volume does not share (the smoothing and
    // the central difference each reach one). What an atlas brick is cut from.
    const void* pack_box(const Dims& box, const Spacing& spacing, const std::vector<float>& p,
                         TexelFormat format);

  private:
    std::vector<float> p_, smooth_, scratch_;
    std::vector<std::uint16_t> texels16_;
    std::vector<std::uint8_t> texels8_;
};

}  // namespace volpaint
