// The trainer window's input queue (trainer/window/input_queue.h): what a slow frame would have
// merged or lost comes out one transition a frame, in the order it happened.
#include <gtest/gtest.h>

#include <initializer_list>
#include <vector>

#include "trainer/window/input_queue.h"

namespace volpaint {
namespace {

constexpr int kCtrl = 341, kS = 83, kQ = 81;  // GLFW_KEY_LEFT_CONTROL, GLFW_KEY_S, GLFW_KEY_Q
constexpr int kLeft = 0;

struct KeyEvent {
    int key;
    bool down;
};
using Keys = std::vector<int>;

void push_keys(InputQueue& queue, std::initializer_list<KeyEvent> events) {
    for (const KeyEvent& e : events) queue.push_key(e.key, e.down);
}

// Replays one frame; which of the tests' keys (Ctrl, S, Q) that frame holds down.
Keys keys_of_next_frame(InputQueue& queue, InputState& state) {
    queue.replay_frame(state);
    Keys down;
    for (const int key : {kCtrl, kS, kQ})
        if (state.keys[key]) down.push_back(key);
    return down;
}

// A tap (press and release before the next frame) is seen pressed for one frame, then released.
TEST(InputQueue, AKeyTapShorterThanAFrameIsSeen) {
    InputQueue queue;
    InputState state;
    push_keys(queue, {{kCtrl, true}, {kS, true}, {kS, false}, {kCtrl, false}});
    EXPECT_EQ(keys_of_next_frame(queue, state), (Keys{kCtrl, kS}));  // Ctrl+S down together
    EXPECT_EQ(keys_of_next_frame(queue, state), Keys{});
    EXPECT_TRUE(queue.empty());
}

// xdotool's chord order (Ctrl down, Q down, Ctrl up, Q up), with Ctrl's press in the frame
// before: Ctrl's release must not join Q's press, or the frame sees a plain Q.
TEST(InputQueue, AModifierReleasedJustAfterItsKeyStaysDownWhileTheKeyIsSeenPressed) {
    InputQueue queue;
    InputState state;
    push_keys(queue, {{kCtrl, true}});
    // A frame came between the two presses.
    EXPECT_EQ(keys_of_next_frame(queue, state), Keys{kCtrl});
    push_keys(queue, {{kQ, true}, {kCtrl, false}, {kQ, false}});
    EXPECT_EQ(keys_of_next_frame(queue, state), (Keys{kCtrl, kQ}));  // Ctrl+Q, not Q
    EXPECT_EQ(keys_of_next_frame(queue, state), Keys{});
    EXPECT_TRUE(queue.empty());
}

// A modifier pressed after a key in one frame waits too: Q then Ctrl is not Ctrl+Q.
TEST(InputQueue, AModifierPressedAfterAKeyIsNotPartOfItsFrame) {
    InputQueue queue;
    InputState state;
    push_keys(queue, {{kQ, true}, {kCtrl, true}});
    EXPECT_EQ(keys_of_next_frame(queue, state), Keys{kQ});
    EXPECT_EQ(keys_of_next_frame(queue, state), (Keys{kCtrl, kQ}));
}

// Three wheel clicks inside one slow frame step three slices, not one.
TEST(InputQueue, EveryWheelClickOfASlowFrameCounts) {
    InputQueue queue;
    InputState state;
    for (int i = 0; i < 3; ++i) queue.push_wheel(-1);
    queue.replay_frame(state);
    EXPECT_FLOAT_EQ(state.wheel, -3);
    queue.replay_frame(state);
    EXPECT_FLOAT_EQ(state.wheel, 0);  // a frame without wheel events has no wheel
}

// Ctrl pressed, the wheel turned twice, Ctrl released, the wheel turned once more, all inside
// one frame: the two clicks zoom (seen with Ctrl down), the last steps the slice (without it).
TEST(InputQueue, TheWheelIsSeenWithTheModifiersItWasTurnedWith) {
    InputQueue queue;
    InputState state;
    push_keys(queue, {{kCtrl, true}});
    queue.push_wheel(1);
    queue.push_wheel(1);
    push_keys(queue, {{kCtrl, false}});
    queue.push_wheel(1);
    EXPECT_EQ(keys_of_next_frame(queue, state), Keys{kCtrl});
    EXPECT_FLOAT_EQ(state.wheel, 0);  // Ctrl went down in this frame: the wheel waits for it
    EXPECT_EQ(keys_of_next_frame(queue, state), Keys{kCtrl});
    EXPECT_FLOAT_EQ(state.wheel, 2);
    EXPECT_EQ(keys_of_next_frame(queue, state), Keys{});
    EXPECT_FLOAT_EQ(state.wheel, 0);
    EXPECT_EQ(keys_of_next_frame(queue, state), Keys{});
    EXPECT_FLOAT_EQ(state.wheel, 1);
    EXPECT_TRUE(queue.empty());
}

// Two drags whose release and next press fall between two frames stay two drags: the UI sees
// the button up for a frame, and the second press where it happened.
TEST(InputQueue, AReleaseAndTheNextPressInOneFrameStayTwoDrags) {
    InputQueue queue;
    InputState state;
    queue.push_cursor(10, 10);
    queue.push_button(kLeft, true);
    queue.push_cursor(20, 10);
    queue.push_cursor(30, 10);
    queue.push_button(kLeft, false);
    queue.push_cursor(100, 50);
    queue.push_button(kLeft, true);
    queue.push_cursor(110, 50);

    std::vector<std::pair<bool, CursorSample>> frames;  // button, cursor at each frame
    std::vector<CursorSample> painted;                  // the path while the button was down
    while (!queue.empty()) {
        queue.replay_frame(state);
        frames.emplace_back(state.buttons[kLeft], state.cursor);
        if (state.buttons[kLeft])
            painted.insert(painted.end(), state.cursor_path.begin(), state.cursor_path.end());
    }
    // Frame by frame: move, press there, drag, release, move, press there, drag.
    ASSERT_EQ(frames.size(), 7u);
    EXPECT_EQ(frames[0], std::pair(false, CursorSample{10, 10}));
    EXPECT_EQ(frames[1], std::pair(true, CursorSample{10, 10}));
    EXPECT_EQ(frames[2], std::pair(true, CursorSample{30, 10}));
    EXPECT_EQ(frames[3], std::pair(false, CursorSample{30, 10}));
    EXPECT_EQ(frames[4], std::pair(false, CursorSample{100, 50}));
    EXPECT_EQ(frames[5], std::pair(true, CursorSample{100, 50}));
    EXPECT_EQ(frames[6], std::pair(true, CursorSample{110, 50}));
    // Nothing between (30, 10) and (100, 50) was painted: the jump happened with the button up.
    const std::vector<CursorSample> expected{{20, 10}, {30, 10}, {110, 50}};
    EXPECT_EQ(painted, expected);
}

// Every move of a slow frame is kept, in order: the drag follows the mouse's path.
TEST(InputQueue, AllMovesOfAFrameAreKept) {
    InputQueue queue;
    InputState state;
    for (int i = 0; i < 50; ++i) queue.push_cursor(float(i), float(i * i));
    EXPECT_EQ(queue.replay_frame(state), 50u);
    ASSERT_EQ(state.cursor_path.size(), 50u);
    EXPECT_EQ(state.cursor_path[7], (CursorSample{7, 49}));
    EXPECT_EQ(state.cursor, (CursorSample{49, 2401}));
    EXPECT_EQ(queue.replay_frame(state), 0u);
    EXPECT_TRUE(state.cursor_path.empty());  // a frame without moves has no path
}

// Codes GLFW can send that Dear ImGui has no slot for (GLFW_KEY_UNKNOWN is -1) are ignored.
TEST(InputQueue, UnknownKeysAndButtonsAreIgnored) {
    InputQueue queue;
    queue.push_key(-1, true);
    queue.push_key(InputState::kKeys, true);
    queue.push_button(InputState::kButtons, true);
    EXPECT_TRUE(queue.empty());
}

// The cursor leaving the window is an event too: the UI stops seeing it where it left.
TEST(InputQueue, LeavingTheWindowIsReplayedInOrder) {
    InputQueue queue;
    InputState state;
    queue.push_cursor(5, 5);
    queue.push_cursor_inside(false);
    queue.replay_frame(state);
    EXPECT_FALSE(state.cursor_inside);
    queue.push_cursor_inside(true);
    queue.push_cursor(6, 6);
    queue.replay_frame(state);
    EXPECT_TRUE(state.cursor_inside);
    EXPECT_EQ(state.cursor, (CursorSample{6, 6}));
}

}  // namespace
}  // namespace volpaint
