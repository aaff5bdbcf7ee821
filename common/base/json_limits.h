#pragma once
// Bounds on JSON text, checked before the parser builds anything: nlohmann builds a node for
// every value, so 20 MB of '[' would be 20 million nested arrays (1.6 GB) and a deep enough
// nesting overflows the stack. The wire (protocol/messages.cpp), session files and stroke files
// all go through these.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace volpaint {

// Nesting any JSON text may have: a session needs 5 levels, a SCENE 4.
inline constexpr int kMaxJsonDepth = 32;

// The deepest nesting of JSON text, counted without parsing (strings skipped); counting stops
// once it passes `stop_past`, which is enough to refuse the text.
int json_nesting_depth(std::span<const std::uint8_t> text, int stop_past = kMaxJsonDepth);
int json_nesting_depth(std::string_view text, int stop_past = kMaxJsonDepth);

// Why `text` is more than `max_bytes` long or nests deeper than kMaxJsonDepth, or "" when
// neither: "JSON of 20971520 bytes exceeds the limit of 16777216".
std::string json_limit_violation(std::string_view text, std::size_t max_bytes);

}  // namespace volpaint
