// The window's input logic without a window: cursor events to drags (a quick drag between two
// frames included), typed characters and special keys to actions, actions to camera, cut planes,
// help and quit; the waiting panel's lines.
#include "renderer/view_controls.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <sstream>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "renderer/frame_loop.h"
#include "renderer/glfw_context.h"

namespace volpaint {
namespace {

using Drags = std::array<double, 3>;

// What `input` gathered: the orbit drag's x and y, the cut plane's drag.
Drags drags(const InputDelta& input) {
    return {input.drag_x, input.drag_y, input.cut_drag};
}

// A whole drag handled in one poll, as at 2 fps: press, three moves, release, then the frame
// takes the input. GLFW's cursor query would already say (130, 85) when the press is handled;
// the events' own positions still give the drag.
TEST(PointerTracker, AQuickDragBetweenTwoFramesKeepsAllItsMotion) {
    PointerTracker pointer;
    InputDelta input;
    pointer.move(100, 80, input);  // hovering: no drag
    pointer.press(PointerButton::Orbit);
    pointer.move(110, 82, input);
    pointer.move(120, 84, input);
    pointer.move(130, 85, input);
    pointer.release(PointerButton::Orbit);
    pointer.move(200, 200, input);  // after the release: not dragged
    EXPECT_EQ(drags(input), (Drags{30, 5, 0}));
}

TEST(PointerTracker, HoveringDoesNothingAndTheRightButtonMovesTheCut) {
    PointerTracker pointer;
    InputDelta input;
    pointer.move(10, 10, input);
    pointer.move(50, 70, input);
    EXPECT_FALSE(moves_view(input));
    pointer.press(PointerButton::Cut);
    pointer.move(50, 40, input);  // 30 px up
    pointer.release(PointerButton::Cut);
    EXPECT_EQ(drags(input), (Drags{0, 0, 30}));
}

// Pressed before any motion was reported: the first motion only tells where the cursor is.
TEST(PointerTracker, APressBeforeAnyMotionStartsAtTheFirstReportedPosition) {
    PointerTracker pointer;
    InputDelta input;
    pointer.press(PointerButton::Orbit);
    pointer.move(300, 300, input);
    pointer.move(305, 301, input);
    EXPECT_EQ(drags(input), (Drags{5, 1, 0}));
}

TEST(ViewKeys, CharactersAndSpecialKeysMapToActions) {
    EXPECT_EQ(view_key_for_char('r'), ViewKey::ResetView);
    EXPECT_EQ(view_key_for_char('c'), ViewKey::ToggleCuts);
    EXPECT_EQ(view_key_for_char('+'), ViewKey::ZoomIn);
    EXPECT_EQ(view_key_for_char('='), ViewKey::ZoomIn);
    EXPECT_EQ(view_key_for_char('-'), ViewKey::ZoomOut);
    EXPECT_EQ(view_key_for_char('h'), ViewKey::ToggleHelp);
    EXPECT_EQ(view_key_for_char(']'), ViewKey::FirstCutForward);
    EXPECT_EQ(view_key_for_char('['), ViewKey::FirstCutBack);
    EXPECT_EQ(view_key_for_char('}'), ViewKey::SecondCutForward);
    EXPECT_EQ(view_key_for_char('{'), ViewKey::SecondCutBack);
    EXPECT_EQ(view_key_for_char('x'), std::nullopt);
    EXPECT_EQ(view_key_for_char(0x00e9), std::nullopt);       // é
    EXPECT_EQ(view_key_for_char(0x100 + 'r'), std::nullopt);  // not 'r' cut to a byte
    EXPECT_EQ(view_key_for_char(0), std::nullopt);
    EXPECT_EQ(view_key_for_glfw_key(GLFW_KEY_ESCAPE), ViewKey::Quit);
    EXPECT_EQ(view_key_for_glfw_key(GLFW_KEY_F1), ViewKey::ToggleHelp);
    EXPECT_EQ(view_key_for_glfw_key(GLFW_KEY_H), std::nullopt);  // typed: the char callback's
}

InputDelta keys(std::vector<ViewKey> k) {
    InputDelta input;
    input.keys = std::move(k);
    return input;
}

TEST(ViewControls, DragOrbitsAndResetReturnsHome) {
    const OrbitCamera home{.azimuth_deg = 90, .elevation_deg = 20, .distance = 2.5f};
    ViewState view{.camera = home};
    InputDelta drag;
    drag.drag_x = 100;
    drag.drag_y = 10;
    apply_input(drag, home, view);
    EXPECT_FLOAT_EQ(view.camera.azimuth_deg, 90 - 30);
    EXPECT_FLOAT_EQ(view.camera.elevation_deg, 23);
    apply_input(keys({ViewKey::ZoomIn, ViewKey::ZoomIn}), home, view);
    EXPECT_LT(view.camera.distance, 2.5f);
    apply_input(keys({ViewKey::ResetView}), home, view);
    EXPECT_FLOAT_EQ(view.camera.azimuth_deg, 90);
    EXPECT_FLOAT_EQ(view.camera.elevation_deg, 20);
    EXPECT_FLOAT_EQ(view.camera.distance, 2.5f);
}

TEST(ViewControls, PlusAndMinusZoomInverseSteps) {
    const OrbitCamera home;
    ViewState view{.camera = home};
    apply_input(keys({ViewKey::ZoomIn}), home, view);
    const float closer = view.camera.distance;
    EXPECT_FLOAT_EQ(closer, home.distance * 0.9f);
    apply_input(keys({ViewKey::ZoomOut, ViewKey::ZoomOut}), home, view);
    EXPECT_GT(view.camera.distance, home.distance);
    apply_input(keys({ViewKey::ZoomIn}), home, view);
    EXPECT_NEAR(view.camera.distance, home.distance, 1e-5f);
}

TEST(ViewControls, CTogglesTheGivenCutsAndKeepsThem) {
    const OrbitCamera home;
    ViewState view{.camera = home, .cuts = {CutPlane{.normal = {0, 0, 1}, .offset = 0.1f}}};
    EXPECT_EQ(active_cuts(view).size(), 1u);
    apply_input(keys({ViewKey::ToggleCuts}), home, view);
    EXPECT_TRUE(active_cuts(view).empty());
    apply_input(keys({ViewKey::ToggleCuts}), home, view);
    ASSERT_EQ(active_cuts(view).size(), 1u);
    EXPECT_FLOAT_EQ(active_cuts(view)[0].offset, 0.1f);
}

// Without --cut, c opens the volume towards the viewer: the plane cuts away the camera's side.
TEST(ViewControls, CWithoutCutsAddsAPlaneFacingTheCamera) {
    const OrbitCamera home{.azimuth_deg = 30};
    ViewState view{.camera = home};
    apply_input(keys({ViewKey::ToggleCuts}), home, view);
    const auto cuts = active_cuts(view);
    ASSERT_EQ(cuts.size(), 1u);
    EXPECT_GT(glm::dot(cuts[0].normal, home.eye()), 0.5f * glm::length(home.eye()));
    EXPECT_NEAR(glm::length(cuts[0].normal), 1.0f, 1e-5f);
    EXPECT_FLOAT_EQ(cuts[0].offset, 0);
}

TEST(ViewControls, BracketsAndRightDragMoveThePlanes) {
    const OrbitCamera home;
    ViewState view{.camera = home, .cuts = {CutPlane{}, CutPlane{.normal = {0, 1, 0}}}};
    apply_input(keys({ViewKey::FirstCutForward, ViewKey::FirstCutForward}), home, view);
    EXPECT_FLOAT_EQ(view.cuts[0].offset, 2 * kCutKeyStep);
    apply_input(keys({ViewKey::FirstCutBack}), home, view);
    EXPECT_FLOAT_EQ(view.cuts[0].offset, kCutKeyStep);
    apply_input(keys({ViewKey::SecondCutBack}), home, view);
    EXPECT_FLOAT_EQ(view.cuts[1].offset, -kCutKeyStep);
    EXPECT_FLOAT_EQ(view.cuts[0].offset, kCutKeyStep);  // the other plane stays
    InputDelta drag;
    drag.cut_drag = 10;
    apply_input(drag, home, view);
    EXPECT_FLOAT_EQ(view.cuts[0].offset, kCutKeyStep + 10 * kCutDragStep);
    // Moving a plane that is toggled off shows it again.
    apply_input(keys({ViewKey::ToggleCuts, ViewKey::FirstCutBack}), home, view);
    EXPECT_EQ(active_cuts(view).size(), 2u);
}

TEST(ViewControls, SecondPlaneKeysNeedASecondPlane) {
    const OrbitCamera home;
    ViewState view{.camera = home, .cuts = {CutPlane{}}};
    apply_input(keys({ViewKey::SecondCutForward}), home, view);
    ASSERT_EQ(view.cuts.size(), 1u);
    EXPECT_FLOAT_EQ(view.cuts[0].offset, 0);
}

TEST(ViewControls, HelpTogglesQuitSticksAndNeitherMovesTheView) {
    const OrbitCamera home;
    ViewState view{.camera = home};
    apply_input(keys({ViewKey::ToggleHelp}), home, view);
    EXPECT_TRUE(view.help);
    apply_input(keys({ViewKey::ToggleHelp}), home, view);
    EXPECT_FALSE(view.help);
    apply_input(keys({ViewKey::Quit}), home, view);
    EXPECT_TRUE(view.quit);
    apply_input({}, home, view);
    EXPECT_TRUE(view.quit);
    EXPECT_FALSE(moves_view(keys({ViewKey::ToggleHelp, ViewKey::Quit})));
    EXPECT_TRUE(moves_view(keys({ViewKey::ZoomIn})));
    EXPECT_FALSE(moves_view({}));
}

// Each key in the key column (before the tab), so a description mentioning it does not count.
TEST(ViewControls, HelpNamesEveryKey) {
    std::vector<std::string> key_words;
    for (const auto& line : help_lines()) {
        std::istringstream words(line.substr(0, line.find('\t')));
        for (std::string w; words >> w;) key_words.push_back(w);
    }
    for (const char* key : {"left-drag", "wheel", "+", "-", "r", "c", "[", "]", "{", "}",
                            "right-drag", "h", "F1", "Esc"})
        EXPECT_NE(std::find(key_words.begin(), key_words.end(), key), key_words.end()) << key;
}

TEST(WaitingPanel, OneClausePerLine) {
    EXPECT_EQ(waiting_lines("connected 127.0.0.1:47811, volume 43%"),
              (std::vector<std::string>{"waiting for the first scene", "connected 127.0.0.1:47811",
                                        "volume 43%"}));
    EXPECT_EQ(waiting_lines("reconnecting h:1 (server h:1: cannot connect: Connection refused)"),
              (std::vector<std::string>{"waiting for the first scene", "reconnecting h:1",
                                        "server h:1: cannot connect: Connection refused"}));
    EXPECT_EQ(waiting_lines("connecting h:1"),
              (std::vector<std::string>{"waiting for the first scene", "connecting h:1"}));
}

}  // namespace
}  // namespace volpaint
