#include "renderer/view_input.h"

namespace volpaint {

std::optional<ViewKey> view_key_for_char(unsigned codepoint) {
    switch (codepoint) {
        case 'r':
        case 'R':
            return ViewKey::ResetView;
        case 'c':
        case 'C':
            return ViewKey::ToggleCuts;
        case '+':
        case '=':
            return ViewKey::ZoomIn;
        case '-':
        case '_':
            return ViewKey::ZoomOut;
        case 'h':
        case 'H':
        case '?':
            return ViewKey::ToggleHelp;
        case ']':
            return ViewKey::FirstCutForward;
        case '[':
            return ViewKey::FirstCutBack;
        case '}':
            return ViewKey::SecondCutForward;
        case '{':
            return ViewKey::SecondCutBack;
        default:
            return std::nullopt;
    }
}

void PointerTracker::move(double x, double y, InputDelta& into) {
    if (last_) {
        if (orbiting_) {
            into.drag_x += x - last_->x;
            into.drag_y += y - last_->y;
        }
        if (cutting_) into.cut_drag -= y - last_->y;  // screen y grows downwards
    }
    last_ = Position{x, y};
}

void PointerTracker::press(PointerButton button) {
    (button == PointerButton::Orbit ? orbiting_ : cutting_) = true;
}

void PointerTracker::release(PointerButton button) {
    (button == PointerButton::Orbit ? orbiting_ : cutting_) = false;
}

}  // namespace volpaint
