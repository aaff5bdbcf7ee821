#pragma once
// What the last action did, or why not, in one line of its own at the foot of the panel: it
// never wraps, so no control above it moves when a message comes or goes. Paths in it are short
// (trainer/window/display_path.h); a line too long for the footer ends in "...", and the whole
// message shows as a tooltip while the mouse is over it.
#include <string>

#include <imgui.h>

namespace volpaint {

// The footer's height at the current text size.
float message_footer_height();

// Draws the footer as its own window at `origin`, `width` wide; an empty message leaves it blank.
void draw_message_footer(const std::string& message, ImVec2 origin, float width);

}  // namespace volpaint
