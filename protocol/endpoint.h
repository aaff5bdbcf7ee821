#pragma once
// "HOST:PORT" as --listen, --connect and volpaint-probe take it: "127.0.0.1:47800",
// "trainer.lab:47800", "[::1]:47800". Port 0 asks the system for a free one (servers only).
#include <cstdint>
#include <string>

namespace volpaint::protocol {

inline constexpr std::uint16_t kDefaultPort = 47800;

struct HostPort {
    std::string host = "127.0.0.1";
    std::uint16_t port = kDefaultPort;
    std::string to_string() const;  // brackets an IPv6 literal
};

// Throws std::invalid_argument naming the text and what is wrong with it.
HostPort parse_host_port(const std::string& text);

}  // namespace volpaint::protocol
