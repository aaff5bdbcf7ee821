#pragma once
// Input files must be regular files: a FIFO blocks its reader forever, a device such as /dev/zero
// never ends, and a folder opens as a "file" of 2^63 bytes. Every reader of a named input
// (volumes and their data files, stroke files, sessions) asks here first, before it opens it.
#include <optional>
#include <string>

namespace volpaint {

// Why `path` is not a regular file (after following symbolic links): "cannot open: no such
// file", "is a folder", "is a FIFO (named pipe), not a regular file", ...; nullopt when it is one.
std::optional<std::string> not_a_regular_file(const std::string& path);

// Throws VolumeError naming `path` and the reason above.
void require_regular_file(const std::string& path);

}  // namespace volpaint
