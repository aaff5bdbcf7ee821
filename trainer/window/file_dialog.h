#pragma once
// Native file choosers for the window's File menu. GTK 3's GtkFileChooserNative: inside a
// sandbox or on a desktop with the XDG portal it shows the desktop's own chooser, elsewhere
// GTK's dialog, so the same code serves GNOME, KDE and a bare X server (tests run under Xvfb).
// Each call blocks until the user chooses or cancels; training goes on in its own thread. GTK
// is used only here (trainer/window/file_dialog_gtk.cpp).
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace volpaint {

struct FileFilter {
    std::string name;                   // "NIfTI (.nii, .nii.gz)"
    std::vector<std::string> patterns;  // "*.nii", "*.nii.gz"
};

enum class ChooserKind { OpenFile, OpenFolder, Save };

struct ChooserRequest {
    ChooserKind kind = ChooserKind::OpenFile;
    std::string title;
    std::string folder;          // where it starts ("" the toolkit's choice)
    std::string suggested_name;  // Save: the name it proposes
    std::vector<FileFilter> filters;
    // Save: GTK asks before the chosen file is replaced; off where the chosen name is a base of
    // several files, whose overwriting the caller asks about itself.
    bool confirm_overwrite = true;
};

// The path chosen, or nothing when the user cancelled. Throws std::runtime_error naming the
// reason when no chooser can be shown (GTK cannot open the display).
std::optional<std::string> choose_path(const ChooserRequest& request);

// The volume formats the trainer reads, for Open (volume_io's list, with "all files").
std::vector<FileFilter> volume_filters();
std::vector<FileFilter> session_filters();
std::vector<FileFilter> weights_filters();

}  // namespace volpaint
