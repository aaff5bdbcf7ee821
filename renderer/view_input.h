#pragma once
// What a window's user did since the last frame, as plain data: the frame loop turns it into
// camera and cut-plane changes (view_controls.h), so the input logic is tested without a window.
#include <optional>
#include <vector>

namespace volpaint {

enum class ViewKey {
    ResetView,         // r
    ToggleCuts,        // c
    ZoomIn,            // + (or =, its unshifted key on US layouts)
    ZoomOut,           // -
    ToggleHelp,        // h, F1
    Quit,              // Esc
    FirstCutForward,   // ]  the first cut plane along its normal (cuts away less)
    FirstCutBack,      // [
    SecondCutForward,  // }
    SecondCutBack,     // {
};

struct InputDelta {
    double drag_x = 0, drag_y = 0;  // pixels dragged with the left button held: orbit
    double cut_drag = 0;            // pixels dragged upwards with the right button: first cut
    double scroll = 0;              // wheel clicks
    std::vector<ViewKey> keys{};    // in the order typed, repeats included
};

// The key a typed character stands for (layout-independent: the character, not the key cap).
std::optional<ViewKey> view_key_for_char(unsigned codepoint);

enum class PointerButton { Orbit, Cut };  // left, right

// Mouse motion between frames from cursor events in the order they happened. The drag starts at
// the last position an event reported, not at where the cursor is when the press is handled:
// at low frame rates a whole quick drag (press, moves, release) is handled in one poll, by which
// time the cursor already rests at the drag's end.
class PointerTracker {
  public:
    void move(double x, double y, InputDelta& into);
    void press(PointerButton button);
    void release(PointerButton button);

  private:
    struct Position {
        double x, y;
    };
    std::optional<Position> last_;  // unknown until the first motion event
    bool orbiting_ = false, cutting_ = false;
};

}  // namespace volpaint
