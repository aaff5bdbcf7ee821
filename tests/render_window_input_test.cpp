// The frame loop driven by scripted input through an off-screen context, as a window's events
// would drive it: Esc ends the loop, h draws the help panel, c takes the cut away and back, and
// before a first scene the waiting panel shows the source's state instead of a black image.
#include <deque>
#include <sstream>

#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "renderer/band_network.h"
#include "renderer/frame_loop.h"
#include "renderer/osmesa_context.h"

namespace volpaint {
namespace {

// OSMesa with a queue of per-frame input, standing in for a window.
class ScriptedContext final : public GlContext {
  public:
    ScriptedContext(int width, int height, std::deque<InputDelta> script)
        : inner_(width, height), script_(std::move(script)) {}
    const GlFunctions& gl() const override { return inner_.gl(); }
    void make_current() override { inner_.make_current(); }
    int width() const override { return inner_.width(); }
    int height() const override { return inner_.height(); }
    void present() override { inner_.present(); }
    InputDelta take_input() override {
        if (script_.empty()) return {};
        InputDelta next = std::move(script_.front());
        script_.pop_front();
        return next;
    }

  private:
    OsMesaContext inner_;
    std::deque<InputDelta> script_;
};

InputDelta key(ViewKey k) {
    InputDelta input;
    input.keys = {k};
    return input;
}

class SilentSource final : public WeightSource {  // a trainer that has not answered yet
  public:
    std::vector<WeightSet> poll() override { return {}; }
    std::string state() const override { return "connecting 127.0.0.1:9, volume 43%"; }
};

int white_pixels(const std::vector<std::uint8_t>& rgb, int width, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = (std::size_t(y) * width + x) * 3;
            n += rgb[i] == 255 && rgb[i + 1] == 255 && rgb[i + 2] == 255;
        }
    return n;
}

struct LoopRun {
    std::size_t frames = 0;
    std::vector<std::uint8_t> last_image;
};

LoopRun run_scripted(std::deque<InputDelta> script, int frames, bool with_scene, int width = 240,
                     int height = 200) {
    ScriptedContext context(width, height, std::move(script));
    VolumeRenderer renderer(context);
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    if (with_scene) renderer.set_scene(test::live_scene(test::small_head(24), spec, 4));
    FixedWeightSource fixed({make_band_network(spec, 70, 135, 4)}, "band");
    SilentSource silent;
    WeightSource& source = with_scene ? static_cast<WeightSource&>(fixed) : silent;
    FrameLoopOptions o;
    o.frames = frames;
    o.overlay = true;
    o.settings.jitter = false;
    std::ostringstream log;
    const auto records = run_frame_loop(context, renderer, source, o, log);
    return {records.size(), renderer.read_rgb()};
}

TEST(WindowInput, EscEndsTheLoopBeforeItsFrames) {
    const LoopRun run = run_scripted({{}, {}, key(ViewKey::Quit)}, 10, true, 32, 32);
    EXPECT_EQ(run.frames, 2u);
}

TEST(WindowInput, HDrawsTheHelpPanelUnderTheStatusLine) {
    const LoopRun plain = run_scripted({}, 1, true);
    const LoopRun help = run_scripted({key(ViewKey::ToggleHelp)}, 1, true);
    // The phantom is not white; the help text is, from below the status band down.
    EXPECT_EQ(white_pixels(plain.last_image, 240, 30, 200), 0);
    EXPECT_GT(white_pixels(help.last_image, 240, 30, 200), 300);
    const LoopRun twice =
        run_scripted({key(ViewKey::ToggleHelp), key(ViewKey::ToggleHelp)}, 2, true);
    EXPECT_EQ(white_pixels(twice.last_image, 240, 30, 200), 0);
}

// Below the status band, whose fps differ from run to run.
std::vector<std::uint8_t> below_status(const LoopRun& run) {
    return {run.last_image.begin() + 30 * 240 * 3, run.last_image.end()};
}

// Each run ends on a frame without input: a key counts as movement, which coarsens the step.
TEST(WindowInput, CAddsACutThatChangesTheImageAndTakesItAwayAgain) {
    const LoopRun plain = run_scripted({}, 1, true);
    const LoopRun cut = run_scripted({key(ViewKey::ToggleCuts), {}}, 2, true);
    const LoopRun back =
        run_scripted({key(ViewKey::ToggleCuts), key(ViewKey::ToggleCuts), {}}, 3, true);
    EXPECT_NE(below_status(plain), below_status(cut));
    EXPECT_EQ(below_status(plain), below_status(back));
}

TEST(WindowInput, BeforeTheFirstSceneTheStateShowsInTheMiddle) {
    const LoopRun run = run_scripted({}, 1, false);
    // Centre rows carry the panel's text (waiting, connecting, volume 43%): not a black image.
    EXPECT_GT(white_pixels(run.last_image, 240, 60, 140), 200);
    EXPECT_EQ(white_pixels(run.last_image, 240, 170, 200), 0);
}

}  // namespace
}  // namespace volpaint
