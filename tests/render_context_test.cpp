// Every context runs the one rendering path: a GLFW window (when a display exists, e.g. under
// xvfb-run) and EGL (device and surfaceless platforms) render the same image as OSMesa; a bad
// size is refused with the reason.
#include <cstdlib>
#include <optional>

#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "renderer/band_network.h"
#include "renderer/egl_context.h"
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

int worst_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    EXPECT_EQ(a.size(), b.size());
    int worst = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
    return worst;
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
    EXPECT_LE(worst_difference(a, render_with(offscreen)), 2);
}

// EGL on one platform against OSMesa; skipped, with EGL's reason, where the platform is missing.
void expect_egl_renders_like_osmesa(EglPlatform platform) {
    std::optional<EglContext> egl;
    try {
        egl.emplace(40, 40, platform);
    } catch (const std::runtime_error& e) {
        GTEST_SKIP() << e.what();
    }
    EXPECT_NE(egl->describe().find("Core Profile"), std::string::npos) << egl->describe();
    EXPECT_NE(egl->describe().find("EGL"), std::string::npos) << egl->describe();
    const auto a = render_with(*egl);
    EXPECT_GT(a[(20 * 40 + 20) * 3], 40);  // something was drawn: not a blank surface
    OsMesaContext offscreen(40, 40);       // current from here on
    EXPECT_LE(worst_difference(a, render_with(offscreen)), 2);
}

TEST(RenderContext, EglDevicePlatformRendersLikeOsMesa) {
    expect_egl_renders_like_osmesa(EglPlatform::Device);
}

TEST(RenderContext, EglSurfacelessPlatformRendersLikeOsMesa) {
    expect_egl_renders_like_osmesa(EglPlatform::Surfaceless);
}

TEST(RenderContext, EglRejectsAnEmptyImage) {
    EXPECT_THROW(EglContext(10, 0), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
