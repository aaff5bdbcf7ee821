#include "protocol/peer_text.h"

#include <cstdio>

namespace volpaint::protocol {

std::string escape_peer_text(std::string_view text, std::size_t max_bytes) {
    const bool cut = text.size() > max_bytes;
    const std::string_view kept = cut ? text.substr(0, max_bytes) : text;
    std::string out;
    out.reserve(kept.size() + 16);
    for (const char c : kept) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f) {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02x", byte);
            out += hex;
        } else if (c == '\\') {
            out += "\\\\";
        } else {
            out += c;
        }
    }
    if (cut) out += "... (" + std::to_string(text.size()) + " bytes)";
    return out;
}

}  // namespace volpaint::protocol
