#pragma once
// A trainer that lies: a real TCP listener on 127.0.0.1 that answers every connection with one
// scripted sequence of real frames (protocol/frame.h, protocol/messages.h) and answers chosen
// requests (e.g. VOLUME_REQUEST) with scripted frames too; it keeps the socket open, so the
// client under test decides when to give up. A client that reconnects hears the same lies again,
// as it would from a broken trainer.
#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <list>
#include <map>
#include <memory>
#include <thread>
#include <vector>

#include <asio.hpp>

#include "protocol/frame_decoder.h"
#include "protocol/messages.h"

namespace volpaint::protocol::testing {

class LyingServer {
  public:
    using Script = std::vector<std::vector<std::uint8_t>>;  // whole frames, sent in order
    using Replies = std::map<MessageType, Script>;          // sent each time that request comes

    explicit LyingServer(Script on_connect, Replies replies = {})
        : on_connect_(std::move(on_connect)),
          replies_(std::move(replies)),
          acceptor_(io_, {asio::ip::make_address("127.0.0.1"), 0}) {
        accept_next();
        thread_ = std::thread([this] { io_.run(); });
    }
    ~LyingServer() {
        io_.stop();
        thread_.join();
    }
    LyingServer(const LyingServer&) = delete;
    LyingServer& operator=(const LyingServer&) = delete;

    std::uint16_t port() const { return acceptor_.local_endpoint().port(); }
    int connections() const { return connections_; }

    // The usual opening: the HELLO that accepts the client, then the given frames.
    static Script after_welcome(Script frames) {
        frames.insert(frames.begin(), encode(Welcome{"lying-server", false}));
        return frames;
    }

  private:
    struct Peer {
        explicit Peer(asio::io_context& io) : socket(io) {}
        asio::ip::tcp::socket socket;
        std::array<std::uint8_t, 4096> buffer;
        FrameDecoder decoder{kMaxClientPayloadBytes};
        std::deque<const std::vector<std::uint8_t>*> outgoing;  // into on_connect_ / replies_
        bool writing = false;
    };

    void accept_next() {
        auto& peer = peers_.emplace_back(std::make_unique<Peer>(io_));
        acceptor_.async_accept(peer->socket, [this, p = peer.get()](const asio::error_code& ec) {
            if (ec) return;
            ++connections_;
            queue(*p, on_connect_);
            read(*p);
            accept_next();
        });
    }
    void queue(Peer& p, const Script& frames) {
        for (const auto& f : frames) p.outgoing.push_back(&f);
        if (!p.writing) write_next(p);
    }
    void write_next(Peer& p) {
        if (p.outgoing.empty()) return;
        p.writing = true;
        asio::async_write(p.socket, asio::buffer(*p.outgoing.front()),
                          [this, &p](const asio::error_code& ec, std::size_t) {
                              p.writing = false;
                              if (ec) return;
                              p.outgoing.pop_front();
                              write_next(p);
                          });
    }
    void read(Peer& p) {
        p.socket.async_read_some(
            asio::buffer(p.buffer), [this, &p](const asio::error_code& ec, std::size_t n) {
                if (ec) return;
                p.decoder.feed(std::span(p.buffer.data(), n));
                while (auto frame = p.decoder.next())
                    if (auto it = replies_.find(frame->type); it != replies_.end())
                        queue(p, it->second);
                read(p);
            });
    }

    const Script on_connect_;
    const Replies replies_;
    asio::io_context io_;
    asio::ip::tcp::acceptor acceptor_;
    std::list<std::unique_ptr<Peer>> peers_;  // touched by the io thread only, once it runs
    std::atomic<int> connections_{0};
    std::thread thread_;
};

}  // namespace volpaint::protocol::testing
