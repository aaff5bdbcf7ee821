// The start-up error dialog (trainer/window/error_dialog.h), in GTK 3 as the file choosers are.
#include <gtk/gtk.h>
#include <unistd.h>

#include <cstdlib>

#include "trainer/window/error_dialog.h"

namespace volpaint {

bool error_needs_dialog() {
    const bool display = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
    return display && !isatty(STDERR_FILENO);
}

bool show_error_dialog(const std::string& title, const std::string& message) {
    if (!gtk_init_check(nullptr, nullptr)) return false;
    GtkWidget* dialog = gtk_message_dialog_new(nullptr, GTK_DIALOG_MODAL, GTK_MESSAGE_ERROR,
                                               GTK_BUTTONS_CLOSE, "%s", title.c_str());
    gtk_message_dialog_format_secondary_text(GTK_MESSAGE_DIALOG(dialog), "%s", message.c_str());
    // The message in the title too: the dialog names what failed even in a window list.
    gtk_window_set_title(GTK_WINDOW(dialog), (title + ": " + message).c_str());
    gtk_dialog_run(GTK_DIALOG(dialog));
    gtk_widget_destroy(dialog);
    while (gtk_events_pending()) gtk_main_iteration();  // unmapped before the program exits
    return true;
}

}  // namespace volpaint
