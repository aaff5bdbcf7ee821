#pragma once
// A connection's bytes, over plain TCP or TLS: the sessions on both ends read and write through
// this one type and never ask which. Plain TCP stays for loopback, where TLS would protect
// nothing; TLS wraps the very same frames for a trainer other machines can reach.
// Internal to the protocol library.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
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
        : stream_(std::in_place_type<Tls>, std::move(socket), tls),
          first_record_(std::make_unique<FirstRecord>()) {
        SSL* ssl = std::get<Tls>(stream_).native_handle();
        SSL_set_msg_callback(ssl, &FirstRecord::note);
        SSL_set_msg_callback_arg(ssl, first_record_.get());  // on the heap: moves keep it
    }

    // After a failed TLS handshake: whether the peer's first bytes began a TLS record (0x16
    // 0x03, a handshake), so a hint that the peer "does not speak TLS" is given only when it
    // does not; nullopt when no bytes came (or over plain TCP).
    std::optional<bool> peer_began_as_tls() const {
        if (!first_record_ || !first_record_->heard) return std::nullopt;
        return first_record_->bytes[0] == 0x16 && first_record_->bytes[1] == 0x03;
    }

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
    // The header of the first record OpenSSL read from the peer.
    struct FirstRecord {
        std::array<std::uint8_t, 2> bytes{};
        bool heard = false;
        static void note(int write_p, int, int content_type, const void* buf, std::size_t len, SSL*,
                         void* arg) {
            auto* self = static_cast<FirstRecord*>(arg);
            if (write_p != 0 || content_type != SSL3_RT_HEADER || len < 2 || self->heard) return;
            const auto* b = static_cast<const std::uint8_t*>(buf);
            self->bytes = {b[0], b[1]};
            self->heard = true;
        }
    };

    static Tcp& lowest(Tcp& s) { return s; }
    static Tcp& lowest(Tls& s) { return s.next_layer(); }
    static const Tcp& lowest(const Tcp& s) { return s; }
    static const Tcp& lowest(const Tls& s) { return s.next_layer(); }

    std::variant<Tcp, Tls> stream_;
    std::unique_ptr<FirstRecord> first_record_;  // with TLS
};

}  // namespace volpaint::protocol
