#pragma once
// The trainer's keys and mouse, as an overlay F1 or ? opens and closes (Esc closes it too).
#include <string>
#include <utility>
#include <vector>

namespace volpaint {

// (what you press, what it does), in the order the overlay lists them.
const std::vector<std::pair<std::string, std::string>>& trainer_controls();

// Draws the overlay centred in the window while `open`; its close button clears `open`.
void draw_help_overlay(bool& open);

}  // namespace volpaint
