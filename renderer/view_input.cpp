#include "renderer/view_input.h"

#include <string_view>

namespace volpaint {

namespace {
// The characters typed for each view action: either case, and a key's shifted and unshifted
// character ('+' and '=') so that no modifier is needed.
struct KeyChars {
    std::string_view chars;
    ViewKey key;
};
constexpr KeyChars kKeyChars[] = {
    {"rR", ViewKey::ResetView},   {"cC", ViewKey::ToggleCuts},      {"+=", ViewKey::ZoomIn},
    {"-_", ViewKey::ZoomOut},     {"hH?", ViewKey::ToggleHelp},     {"]", ViewKey::FirstCutForward},
    {"[", ViewKey::FirstCutBack}, {"}", ViewKey::SecondCutForward}, {"{", ViewKey::SecondCutBack},
};
}  // namespace

std::optional<ViewKey> view_key_for_char(unsigned codepoint) {
    if (codepoint > 127) return std::nullopt;
    for (const KeyChars& k : kKeyChars)
        if (k.chars.find(static_cast<char>(codepoint)) != std::string_view::npos) return k.key;
    return std::nullopt;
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
