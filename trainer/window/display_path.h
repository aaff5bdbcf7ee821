#pragma once
// Paths as the window shows them in one line: the home folder as "~", and a path longer than the
// room for it cut in the middle ("~/data/.../sub-01_T1w.nii.gz"), keeping its start (where it
// lives) and its end (the file's name), which tell paths apart.
#include <cstddef>
#include <string>

namespace volpaint {

// `home` "" leaves the path's start as it is; a path that fits `max_chars` is not cut.
std::string display_path(const std::string& path, const std::string& home, std::size_t max_chars);

// The same for every path inside a message ("saved /home/ann/s.vps"): each word that begins
// with '/' (after a quote or bracket) is shortened; the rest of the text is left alone.
std::string shorten_paths(const std::string& text, const std::string& home,
                          std::size_t max_path_chars);

// $HOME, or "" when it is unset.
std::string home_folder();

}  // namespace volpaint
