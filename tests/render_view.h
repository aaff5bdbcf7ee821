#pragma once
// A small off-screen view of a renderer for tests: 64^2 OSMesa, a fixed oblique camera, no
// jitter, so two renders of one scene are pixel-equal.
#include <cstdint>
#include <vector>

#include "renderer/osmesa_context.h"
#include "renderer/volume_renderer.h"

namespace volpaint::test {

struct RenderView {
    static constexpr int kSize = 64;
    OsMesaContext context{kSize, kSize};
    VolumeRenderer renderer{context};
    OrbitCamera camera{.azimuth_deg = 60, .elevation_deg = 25, .distance = 2.2f};

    std::vector<std::uint8_t> render() {
        RenderSettings rs;
        rs.jitter = false;
        renderer.render(camera, rs);
        return renderer.read_rgb();
    }
};

}  // namespace volpaint::test
