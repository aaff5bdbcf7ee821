#pragma once
// Key, mouse button and cursor events kept in the order the window system gave them, and handed
// to the UI one transition a frame. Dear ImGui 1.86 (Debian's) polls keys and buttons once per
// frame, so at a few frames a second a tap shorter than a frame vanished (Ctrl+S ignored) and a
// release followed by the next press inside one frame joined two drags into one, with a straight
// line painted between them. Dear ImGui 1.87 solved it with an event queue that trickles
// transitions; this is that queue for 1.86: GLFW's callbacks push, the frame replays.
//
// The rule per frame: events are applied in order until
//   - a mouse button changes: it is applied alone, at the cursor where it happened (a press ends
//     the frame before the drag moves on; a release waits for a frame of its own, so the moves
//     before it are painted while the button is still down);
//   - a key changes a second time (press and release of a tap fall in two frames);
//   - a modifier (Ctrl, Shift, Alt, Super) changes after another key went down: a chord's
//     modifier released just after its key (xdotool's order, and a quick hand's) would otherwise
//     be up in the very frame the key is seen pressed, and Ctrl+Q arrive as a plain Q.
//   - the wheel turns after a key or button changed in this frame, or a key or button changes
//     after the wheel turned: a wheel step is seen with the modifiers held when it happened
//     (Ctrl + wheel zooms, the wheel alone steps the slice), never with the next ones.
// Cursor moves applied in a frame are all kept (cursor_path), so a drag paints exactly the
// samples between its press and its release, however slow the frames. Wheel steps applied in a
// frame are summed (wheel), so a slow frame steps the slice as often as the wheel clicked.
#include <array>
#include <cstddef>
#include <deque>
#include <vector>

namespace volpaint {

struct CursorSample {
    float x = 0, y = 0;
    bool operator==(const CursorSample&) const = default;
};

// What the UI sees during one frame.
struct InputState {
    static constexpr int kKeys = 512;  // Dear ImGui 1.86's io.KeysDown, indexed by GLFW key
    static constexpr int kButtons = 5;
    // GLFW_KEY_LEFT_SHIFT .. GLFW_KEY_RIGHT_SUPER: the keys Dear ImGui reads as io.KeyCtrl etc.
    static constexpr int kFirstModifier = 340, kLastModifier = 347;
    std::array<bool, kKeys> keys{};
    std::array<bool, kButtons> buttons{};
    bool cursor_inside = true;  // false after the cursor left the window
    CursorSample cursor;
    std::vector<CursorSample> cursor_path;  // every cursor position applied this frame, in order
    float wheel = 0;                        // the wheel's steps applied this frame (up > 0)
};

class InputQueue {
  public:
    void push_key(int key, bool down);
    void push_button(int button, bool down);
    void push_cursor(float x, float y);
    void push_cursor_inside(bool inside);
    void push_wheel(float steps);

    // Applies this frame's share of the queued events to `state` (see the rule above); returns
    // how many were applied.
    std::size_t replay_frame(InputState& state);
    bool empty() const { return events_.empty(); }

  private:
    enum class Kind { Key, Button, Cursor, Inside, Wheel };
    struct Event {
        Kind kind;
        int code = 0;       // key or button
        bool down = false;  // pressed, or inside the window
        CursorSample at;    // Cursor: where; Wheel: at.y, the steps
    };
    // Out-of-range codes (GLFW_KEY_UNKNOWN is -1) are never queued, so replay indexes freely.
    std::deque<Event> events_;
};

}  // namespace volpaint
