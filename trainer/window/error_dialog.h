#pragma once
// A start-up failure said in a dialog as well as on stderr, for a trainer started from the
// desktop menu or a file manager (the .desktop file's Exec line): there, stderr goes nowhere a
// person sees, and the window that would have opened simply never appears. GTK 3's message
// dialog (trainer/window/error_dialog_gtk.cpp), the toolkit the file choosers use.
#include <string>

namespace volpaint {

// True when a dialog is the only way the message reaches anyone: a display is there and stderr
// is not a terminal.
bool error_needs_dialog();

// Shows `message` under `title` with a Close button and returns when it is closed; returns false
// at once when GTK cannot open the display.
bool show_error_dialog(const std::string& title, const std::string& message);

}  // namespace volpaint
