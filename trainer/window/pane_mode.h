#pragma once
// --3d-view: whether the trainer's window shows the 3-D pane (trainer/window/volume_pane.h).
#include <stdexcept>
#include <string>

namespace volpaint {

// Auto: shown while its first frames stay within the painting frame budget (30 fps).
enum class PaneMode { On, Off, Auto };

inline PaneMode parse_pane_mode(const std::string& text) {
    if (text == "on") return PaneMode::On;
    if (text == "off") return PaneMode::Off;
    if (text == "auto") return PaneMode::Auto;
    throw std::invalid_argument("--3d-view: expected on, off or auto, got '" + text + "'");
}

}  // namespace volpaint
