#include "renderer/components/brick_pages.h"

#include "renderer/brick_texels.h"

namespace volpaint {

namespace {
// xyz: the atlas coordinate of volume texture coordinate p; w: 1 where its brick is resident.
// The page of a brick is the affine map from level-0 voxels to the atlas (bricked_volume.h):
// one fetch and one multiply-add per sample.
constexpr const char* kAtlasPoint = R"(vec4 atlas_point(vec3 p) {
    vec3 v = clamp(p, 0.0, 1.0) * uVolumeVoxels;
    vec4 page = texelFetch(uPages, min(ivec3(v * (1.0 / float(kBrickEdge))), uPageCount - 1), 0);
    return vec4((v * page.w + page.xyz) * uAtlasTexel, page.w > 0.0 ? 1.0 : 0.0);
}
)";
}  // namespace

std::string BrickPages::declarations(const ShaderLayout& l) const {
    if (!l.bricked) return "";
    return "const int kBrickEdge = " + std::to_string(kBrickEdge) +
           ";  // common/volume/brick_grid.h\n" + pages_.declaration() +
           volume_voxels_.declaration() + page_count_.declaration() + atlas_texel_.declaration() +
           kAtlasPoint;
}

void BrickPages::locate(const UniformLookup& at) {
    for (Uniform* u : {&pages_, &volume_voxels_, &page_count_, &atlas_texel_}) u->locate(at);
}

void BrickPages::set(const GlFunctions& gl, const BrickGrid& grid,
                     const std::array<int, 3>& slots) const {
    const Dims& d = grid.dims();
    const auto c = grid.counts();
    gl.Uniform1i(pages_.location(), kUnit);
    gl.Uniform3f(volume_voxels_.location(), float(d.x), float(d.y), float(d.z));
    gl.Uniform3i(page_count_.location(), GLint(c[0]), GLint(c[1]), GLint(c[2]));
    gl.Uniform3f(atlas_texel_.location(), 1.0f / float(slots[0] * kSlotSide),
                 1.0f / float(slots[1] * kSlotSide), 1.0f / float(slots[2] * kSlotSide));
}

}  // namespace volpaint
