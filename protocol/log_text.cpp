#include "protocol/log_text.h"

#include <algorithm>

namespace volpaint::protocol {

namespace {

void append_escaped(std::string& out, unsigned char c) {
    static constexpr char kHex[] = "0123456789abcdef";
    if (c == '\\') {
        out += "\\\\";
    } else if (c >= 0x20 && c < 0x7f) {
        out += static_cast<char>(c);
    } else {
        out += "\\x";
        out += kHex[c >> 4];
        out += kHex[c & 0xf];
    }
}

}  // namespace

std::string log_safe(std::string_view peer_text, std::size_t max_bytes) {
    std::string out;
    out.reserve(std::min(peer_text.size(), max_bytes) + 24);
    for (std::size_t i = 0; i < peer_text.size(); ++i) {
        const std::size_t before = out.size();
        append_escaped(out, static_cast<unsigned char>(peer_text[i]));
        if (out.size() > max_bytes) {
            out.resize(before);  // never half an escape
            return out + "... (" + std::to_string(peer_text.size()) + " bytes)";
        }
    }
    return out;
}

}  // namespace volpaint::protocol
