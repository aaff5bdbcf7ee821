#pragma once
// A connection's bytes, over plain TCP or TLS: the sessions on both ends read and write through
// this one type and never ask which. Plain TCP stays for loopback, where TLS would protect
// nothing; TLS wraps the very same frames for a trainer other machines can reach.
// Internal to the protocol library.
#include <utility>
#include <variant>

#include <asio.hpp>
#include <asio/ssl.hpp>

namespace volpaint::protocol {

class ByteStream {
  public:
    using Tcp = asio::ip::tcp::socket;
    using Tls = asio::ssl::stream<Tcp>;

    explicit ByteStream(Tcp socket) : stream_(std::in_place_type<Tcp>, std::move(socket)) {}
    ByteStream(Tcp socket, asio::ssl::context& tls)
        : stream_(std::in_place_type<Tls>, std::move(socket), tls) {}

    Tls* tls() { return std::get_if<Tls>(&stream_); }  // nullptr over plain TCP
    Tcp& tcp() {  // options, addresses, shutdown and close act on the TCP layer
        return std::visit([](auto& s) -> Tcp& { return lowest(s); }, stream_);
    }
    const Tcp& tcp() const {
        return std::visit([](const auto& s) -> const Tcp& { return lowest(s); }, stream_);
    }

    template <typename Buffers, typename Handler>
    void async_read_some(const Buffers& buffers, Handler&& handler) {
        std::visit([&](auto& s) { s.async_read_some(buffers, std::forward<Handler>(handler)); },
                   stream_);
    }

    template <typename Buffers, typename Handler>
    void async_write(const Buffers& buffers, Handler&& handler) {
        std::visit([&](auto& s) { asio::async_write(s, buffers, std::forward<Handler>(handler)); },
                   stream_);
    }

  private:
    static Tcp& lowest(Tcp& s) { return s; }
    static Tcp& lowest(Tls& s) { return s.next_layer(); }
    static const Tcp& lowest(const Tcp& s) { return s; }
    static const Tcp& lowest(const Tls& s) { return s.next_layer(); }

    std::variant<Tcp, Tls> stream_;
};

}  // namespace volpaint::protocol
