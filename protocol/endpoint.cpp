#include "protocol/endpoint.h"

#include <charconv>
#include <stdexcept>

namespace volpaint::protocol {

std::string HostPort::to_string() const {
    const bool ipv6 = host.find(':') != std::string::npos;
    return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

HostPort parse_host_port(const std::string& text) {
    const auto fail = [&](const std::string& why) {
        return std::invalid_argument("address '" + text + "': " + why + " (expected HOST:PORT)");
    };
    const auto colon = text.rfind(':');
    if (colon == std::string::npos) throw fail("no port");
    std::string host = text.substr(0, colon);
    const std::string port_text = text.substr(colon + 1);
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']')
        host = host.substr(1, host.size() - 2);
    else if (host.find(':') != std::string::npos)
        throw fail("an IPv6 address needs brackets");
    if (host.empty()) throw fail("no host");
    unsigned port = 0;
    const auto [end, ec] =
        std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
    if (port_text.empty() || ec != std::errc() || end != port_text.data() + port_text.size() ||
        port > 65535)
        throw fail("port '" + port_text + "' is not a number from 0 to 65535");
    return {host, static_cast<std::uint16_t>(port)};
}

}  // namespace volpaint::protocol
