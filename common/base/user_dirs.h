#pragma once
// Where volpaint keeps a user's own files, by the XDG base-directory convention, so that a
// trainer's TLS identity and a renderer's trusted trainers survive restarts and stay per user.
#include <filesystem>

namespace volpaint {

// $XDG_CONFIG_HOME/volpaint, else $HOME/.config/volpaint. Throws std::runtime_error when neither
// variable is set (a service account without a home: pass the path by flag instead).
std::filesystem::path user_config_dir();

// $XDG_DATA_HOME/volpaint, else $HOME/.local/share/volpaint: the trainer's sessions, one per
// volume. Throws std::runtime_error when neither variable is set.
std::filesystem::path user_data_dir();

// Creates `dir` and its parents; the last level gets mode 0700 when it is new (it may hold keys).
// Throws std::runtime_error naming the folder when it cannot.
void make_private_dir(const std::filesystem::path& dir);

}  // namespace volpaint
