#pragma once
// A peer's text (HELLO name, ERROR code and reason, anything a parser quotes from its bytes) made
// safe for one log line: a peer must not be able to end our line, start a forged one, colour the
// terminal, or grow the log by what it sends.
#include <cstddef>
#include <string>
#include <string_view>

namespace volpaint::protocol {

// Default cap on what a peer's text adds to a line, before the "... (N bytes)" suffix.
inline constexpr std::size_t kMaxPeerTextInLog = 160;

// Printable ASCII passes, a backslash becomes "\\", every other byte (control characters, DEL,
// bytes of 0x80 and up) "\xNN". Past max_bytes of output the text is cut at a whole escape and
// ends "... (N bytes)", N the original size, so the reader knows it was cut and by how much.
std::string log_safe(std::string_view peer_text, std::size_t max_bytes = kMaxPeerTextInLog);

}  // namespace volpaint::protocol
