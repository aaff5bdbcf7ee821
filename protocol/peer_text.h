#pragma once
// Text a peer sent (an ERROR reason, a server name) made safe to print on a terminal or in a log:
// a lying peer must not be able to move the cursor, clear the screen or flood the output.
#include <cstddef>
#include <string>
#include <string_view>

namespace volpaint::protocol {

inline constexpr std::size_t kPeerTextMaxBytes = 256;

// Control characters (below 0x20, and 0x7f) become \xNN and a backslash becomes \\, so the output
// is one line of printable bytes (UTF-8 above 0x7f is kept). Text over max_bytes is cut there and
// ends with "... (N bytes)", N the original size.
std::string escape_peer_text(std::string_view text, std::size_t max_bytes = kPeerTextMaxBytes);

}  // namespace volpaint::protocol
