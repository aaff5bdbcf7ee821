#pragma once
// Where a volume's session is kept when --session names none: one file per volume,
// named by the volume's hash, under $XDG_DATA_HOME/volpaint/sessions, so a second scan in the
// same folder gets its own session instead of being refused by the first one's.
#include <string>

namespace volpaint {

// `volume_hash` as format_volume_hash writes it; creates the folder. Throws std::runtime_error
// naming the folder when it cannot be made, or when no XDG_DATA_HOME or HOME is set.
std::string default_session_path(const std::string& volume_hash);

}  // namespace volpaint
