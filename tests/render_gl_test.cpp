// GL hygiene: the context meets the one version floor, glGetError checks name the error and the
// place, handles are typed, and uniform locations are looked up when a program is linked, never
// while rendering a frame.
#include <cstdio>
#include <type_traits>

#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "renderer/band_network.h"
#include "renderer/gl_check.h"
#include "renderer/gl_handle.h"
#include "renderer/gl_version.h"
#include "renderer/osmesa_context.h"
#include "renderer/text_overlay.h"
#include "renderer/volume_renderer.h"

namespace volpaint {
namespace {

static_assert(!std::is_convertible_v<GlTexture, GlBuffer> &&
                  !std::is_convertible_v<GlBuffer, GlProgram>,
              "GL handles are typed");

TEST(RenderGl, OsMesaContextMeetsTheVersionFloor) {
    OsMesaContext context(4, 4);
    int major = 0, minor = 0;
    const std::string version = context.describe();
    ASSERT_EQ(std::sscanf(version.c_str(), "%d.%d", &major, &minor), 2) << version;
    EXPECT_GE(major * 10 + minor, kGlVersion.major * 10 + kGlVersion.minor) << version;
}

TEST(RenderGl, ErrorCheckNamesTheErrorAndThePlaceAndClearsIt) {
    OsMesaContext context(4, 4);
    const GlFunctions& gl = context.gl();
    EXPECT_NO_THROW(throw_on_gl_error(gl, "a clean start"));
    gl.Enable(GLenum(0xDEAD));  // not a capability: GL_INVALID_ENUM
    try {
        throw_on_gl_error(gl, "the test's glEnable");
        FAIL() << "expected a GL error";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "GL error GL_INVALID_ENUM after the test's glEnable");
    }
    EXPECT_NO_THROW(throw_on_gl_error(gl, "the error was taken"));
    EXPECT_EQ(gl_error_name(GL_INVALID_OPERATION), "GL_INVALID_OPERATION");
    EXPECT_EQ(gl_error_name(0x50a), "GL error 0x50a");  // a code the table does not know
}

TEST(RenderGl, MovedHandleOwnsTheObjectOnce) {
    OsMesaContext context(4, 4);
    GlBuffer a = make_buffer(context.gl());
    const GLuint id = a.id();
    ASSERT_NE(id, 0u);
    GlBuffer b = std::move(a);
    EXPECT_FALSE(a);
    EXPECT_EQ(b.id(), id);
    b.reset();
    EXPECT_FALSE(b);
}

// glGetUniformLocation calls through a context whose table counts them. A GL entry point is a
// plain function pointer, so the count and the real function live in statics of this test.
struct LocationCount {
    static inline PFNGLGETUNIFORMLOCATIONPROC real = nullptr;
    static inline int calls = 0;
    static GLint APIENTRY counted(GLuint program, const GLchar* name) {
        ++calls;
        return real(program, name);
    }
};

class CountingContext final : public GlContext {
  public:
    explicit CountingContext(OsMesaContext& inner) : inner_(inner), gl_(inner.gl()) {
        LocationCount::real = inner.gl().GetUniformLocation;
        LocationCount::calls = 0;
        gl_.GetUniformLocation = &LocationCount::counted;
    }
    const GlFunctions& gl() const override { return gl_; }
    void make_current() override { inner_.make_current(); }
    int width() const override { return inner_.width(); }
    int height() const override { return inner_.height(); }
    void present() override { inner_.present(); }

  private:
    OsMesaContext& inner_;
    GlFunctions gl_;
};

TEST(RenderGl, FramesLookUpNoUniformLocation) {
    OsMesaContext offscreen(32, 32);
    CountingContext context(offscreen);
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    VolumeRenderer r(context);
    r.set_scene(test::live_scene(test::small_head(16), spec, 4));
    r.update_weights(make_band_network(spec, 70, 135, 4));
    TextOverlay overlay(context.gl());
    EXPECT_GT(LocationCount::calls, 0);  // once per program, after linking
    LocationCount::calls = 0;
    for (int frame = 0; frame < 3; ++frame) {
        r.render(OrbitCamera{}, RenderSettings{.cuts = {CutPlane{}}});
        overlay.draw("frame", 32, 32);
    }
    WeightSet next = make_band_network(spec, 60, 140, 4);
    next.version += 1;
    r.update_weights(next);  // a new version uploads uniforms, through the cached locations
    r.render(OrbitCamera{}, RenderSettings{});
    EXPECT_EQ(LocationCount::calls, 0);
    EXPECT_NO_THROW(throw_on_gl_error(context.gl(), "the frames"));
}

}  // namespace
}  // namespace volpaint
