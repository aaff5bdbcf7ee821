// Both contexts run the one rendering path: a GLFW window (when a display exists, e.g. under
// xvfb-run) renders the same image as OSMesa; a bad OSMesa size is refused with the reason.
#include <cstdlib>

#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "renderer/band_network.h"
#include "renderer/glfw_context.h"
#include "renderer/osmesa_context.h"
#include "renderer/text_overlay.h"
#include "renderer/volume_renderer.h"

namespace volpaint {
namespace {

std::vector<std::uint8_t> render_with(GlContext& context) {
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    VolumeRenderer r(context);
    r.set_scene(test::live_scene(test::small_head(24), spec, 4));
    r.update_weights(make_band_network(spec, 70, 135, 4));
    r.render(OrbitCamera{}, RenderSettings{});
    context.gl().Finish();
    return r.read_rgb();
}

TEST(RenderContext, OsMesaIsCoreProfileAndRendersBottomUpCorrectly) {
    OsMesaContext context(40, 40);
    EXPECT_NE(context.describe().find("Core Profile"), std::string::npos) << context.describe();
    const auto img = render_with(context);
    ASSERT_EQ(img.size(), 40u * 40u * 3u);
    // The phantom sits in the middle: the centre pixel is lit, the corners are background.
    EXPECT_GT(img[(20 * 40 + 20) * 3], 40);
    EXPECT_EQ(img[0], 0);
}

// The status line lands in the top band: white glyph pixels there, nothing below.
TEST(RenderContext, OverlayDrawsItsLineAtTheTop) {
    OsMesaContext context(200, 60);
    VolumeRenderer r(context);
    r.set_scene(test::live_scene(test::small_head(16), FeatureSpec::paper_scalar(), 4));
    r.render(OrbitCamera{.distance = 20}, RenderSettings{});  // tiny volume: the rest is black
    TextOverlay overlay(context.gl());
    overlay.draw("volpaint 12 fps v3", 200, 60);
    context.gl().Finish();
    const auto img = r.read_rgb();
    const auto white_in_rows = [&](int y0, int y1) {
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < 200; ++x) n += img[(std::size_t(y) * 200 + x) * 3] == 255;
        return n;
    };
    EXPECT_GT(white_in_rows(0, 28), 50);
    EXPECT_EQ(white_in_rows(30, 60), 0);
}

TEST(RenderContext, OsMesaRejectsAnEmptyImage) {
    EXPECT_THROW(OsMesaContext(0, 10), std::invalid_argument);
}

TEST(RenderContext, GlfwWindowRendersLikeOsMesa) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) GTEST_SKIP() << "no DISPLAY (run under xvfb-run to include)";
    GlfwContext window(40, 40, "volpaint test");
    if (window.width() != 40 || window.height() != 40) GTEST_SKIP() << "window manager resized";
    const auto a = render_with(window);
    OsMesaContext offscreen(40, 40);  // current from here on
    const auto b = render_with(offscreen);
    int worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
    EXPECT_LE(worst, 2);
}

}  // namespace
}  // namespace volpaint
