// The one file that speaks GTK (trainer/window/file_dialog.h).
#include <gtk/gtk.h>

#include <memory>

#include "trainer/window/file_dialog.h"

namespace volpaint {

namespace {

struct GObjectUnref {
    void operator()(gpointer object) const { g_object_unref(object); }
};
using Chooser = std::unique_ptr<GtkFileChooserNative, GObjectUnref>;

struct GFree {
    void operator()(gchar* text) const { g_free(text); }
};

// gtk_init_check returns at once when GTK is already up, so this needs no flag of its own.
void start_gtk() {
    if (!gtk_init_check(nullptr, nullptr))
        throw std::runtime_error("file chooser: GTK cannot open the display (" +
                                 std::string(g_getenv("DISPLAY") ? g_getenv("DISPLAY") : "unset") +
                                 ")");
}

GtkFileChooserAction action_of(ChooserKind kind) {
    switch (kind) {
        case ChooserKind::OpenFile:
            return GTK_FILE_CHOOSER_ACTION_OPEN;
        case ChooserKind::OpenFolder:
            return GTK_FILE_CHOOSER_ACTION_SELECT_FOLDER;
        case ChooserKind::Save:
            return GTK_FILE_CHOOSER_ACTION_SAVE;
    }
    return GTK_FILE_CHOOSER_ACTION_OPEN;
}

void add_filters(GtkFileChooser* chooser, const std::vector<FileFilter>& filters) {
    for (const FileFilter& f : filters) {
        GtkFileFilter* filter = gtk_file_filter_new();  // owned by the chooser once added
        gtk_file_filter_set_name(filter, f.name.c_str());
        for (const std::string& p : f.patterns) gtk_file_filter_add_pattern(filter, p.c_str());
        gtk_file_chooser_add_filter(chooser, filter);
    }
}

// Lets GTK unmap the closed dialog before the window draws its next frame.
void drain_gtk_events() {
    while (gtk_events_pending()) gtk_main_iteration();
}

}  // namespace

std::optional<std::string> choose_path(const ChooserRequest& request) {
    start_gtk();
    const bool saving = request.kind == ChooserKind::Save;
    Chooser native(gtk_file_chooser_native_new(request.title.c_str(), nullptr,
                                               action_of(request.kind), saving ? "_Save" : "_Open",
                                               "_Cancel"));
    auto* chooser = GTK_FILE_CHOOSER(native.get());
    if (!request.folder.empty())
        gtk_file_chooser_set_current_folder(chooser, request.folder.c_str());
    if (saving) {
        gtk_file_chooser_set_do_overwrite_confirmation(chooser, request.confirm_overwrite);
        if (!request.suggested_name.empty())
            gtk_file_chooser_set_current_name(chooser, request.suggested_name.c_str());
    }
    add_filters(chooser, request.filters);
    const gint response = gtk_native_dialog_run(GTK_NATIVE_DIALOG(native.get()));
    std::optional<std::string> chosen;
    if (response == GTK_RESPONSE_ACCEPT) {
        std::unique_ptr<gchar, GFree> name(gtk_file_chooser_get_filename(chooser));
        if (name) chosen = name.get();
    }
    gtk_native_dialog_destroy(GTK_NATIVE_DIALOG(native.get()));
    drain_gtk_events();
    return chosen;
}

}  // namespace volpaint
