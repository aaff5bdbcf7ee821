#pragma once
// Real-socket helpers for the protocol tests: a server with short timeouts on an ephemeral port,
// a raw peer that speaks (or breaks) the wire by hand, and polling loops with deadlines.
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <asio.hpp>

#include "protocol/client.h"
#include "protocol/frame_decoder.h"
#include "protocol/messages.h"
#include "protocol/server.h"

namespace volpaint::protocol::testing {

using namespace std::chrono_literals;

// Lines the server logged, kept so a test can show them on failure.
class LogSink {
  public:
    std::function<void(const std::string&)> callback() {
        return [this](const std::string& line) {
            std::lock_guard lock(mutex_);
            lines_.push_back(line);
        };
    }
    std::string text() const {
        std::lock_guard lock(mutex_);
        std::string all;
        for (const auto& l : lines_) all += l + "\n";
        return all;
    }

  private:
    mutable std::mutex mutex_;
    std::vector<std::string> lines_;
};

inline ServerOptions fast_server_options(LogSink& log, std::uint16_t port = 0) {
    ServerOptions o;
    o.listen = {"127.0.0.1", port};
    o.handshake_timeout = 300ms;
    o.idle_timeout = 5s;
    o.write_timeout = 300ms;
    o.keepalive = 200ms;
    o.linger = 200ms;
    // Some tests connect 256 clients at once, all from 127.0.0.1: more than a real host would.
    o.max_handshakes_per_address = o.max_handshakes;
    o.peer_limits.backoff_initial = 20ms;  // token back-off short enough for tests
    o.peer_limits.backoff_max = 100ms;
    o.log = log.callback();
    return o;
}

inline ClientOptions fast_client_options(std::uint16_t port, std::string token = {}) {
    ClientOptions o;
    o.server = {"127.0.0.1", port};
    o.token = std::move(token);
    o.connect_timeout = 1s;
    o.stale_after = 1s;
    o.dead_after = 3s;
    o.backoff_initial = 20ms;
    o.backoff_max = 200ms;
    return o;
}

// A scalar 11-8-1 network whose weights encode `marker`, so a test can tell versions apart.
inline WeightSet make_weights(std::uint32_t material, std::uint64_t version, int inputs = 11,
                              int hidden = 8) {
    WeightSet w;
    w.material_id = material;
    w.version = version;
    w.inputs = inputs;
    w.hidden = hidden;
    for (int i = 0; i < inputs * hidden; ++i) w.w1.push_back(0.01f * float(i) - 0.3f);
    for (int h = 0; h < hidden; ++h) {
        w.b1.push_back(0.1f * float(h));
        w.w2.push_back(-0.2f * float(h) + 0.5f);
    }
    w.b2 = float(version);
    return w;
}

inline Scene make_scene(std::uint64_t version, const VolumeIdentity& volume = {}) {
    Scene s;
    s.version = version;
    s.volume = volume;
    s.spec = FeatureSpec::paper_scalar();
    s.materials = {{1, {"brain", {0.9f, 0.7f, 0.6f}, 0.4f, {}}, false, 8}};
    return s;
}

// Polls every client until done() holds or the time is up; returns done().
template <typename Done>
bool poll_until(std::vector<Client*> clients, Done done, std::chrono::milliseconds timeout = 3s) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
        for (Client* c : clients) c->poll();
        if (done()) return true;
        std::this_thread::sleep_for(200us);
    }
    return done();
}

// Waits (sleeping) until done() holds or the time is up; returns done().
template <typename Done>
bool wait_until(Done done, std::chrono::milliseconds timeout = 3s) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (!done() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(1ms);
    return done();
}

template <typename Done>
bool poll_until(Client& client, Done done, std::chrono::milliseconds timeout = 3s) {
    return poll_until(std::vector<Client*>{&client}, done, timeout);
}

// A hand-driven TCP peer: sends any bytes, reads frames with a deadline.
class RawPeer {
  public:
    // from: the source address; any of 127.0.0.0/8 works on Linux, so a test can play several
    // hosts (the server keeps its budgets and back-off per source address).
    explicit RawPeer(std::uint16_t port, const std::string& from = "127.0.0.1") : socket_(io_) {
        const auto loopback = asio::ip::make_address("127.0.0.1");
        socket_.open(asio::ip::tcp::v4());
        socket_.bind({asio::ip::make_address(from), 0});
        socket_.connect({loopback, port});
        socket_.set_option(asio::ip::tcp::no_delay(true));
    }
    void send(const std::vector<std::uint8_t>& bytes) { asio::write(socket_, asio::buffer(bytes)); }
    void send_text(const std::string& text) { asio::write(socket_, asio::buffer(text)); }
    void shutdown_send() { socket_.shutdown(asio::ip::tcp::socket::shutdown_send); }
    void close() { socket_.close(); }
    void hello(const std::string& token = {}, const std::string& name = "raw-peer") {
        send(encode(Hello{name, token}));
    }

    // The next frame, or nothing at end of stream or deadline.
    std::optional<Frame> read_frame(std::chrono::milliseconds timeout = 2s) {
        const auto until = std::chrono::steady_clock::now() + timeout;
        while (true) {
            if (auto f = decoder_.next()) return f;
            if (eof_ || !read_some(until)) return std::nullopt;
        }
    }
    // The next frame that is not of type skip (e.g. skip SCENE and keep-alives).
    std::optional<Frame> read_frame_of(MessageType type, std::chrono::milliseconds timeout = 2s) {
        const auto until = std::chrono::steady_clock::now() + timeout;
        while (auto f = read_frame(std::chrono::duration_cast<std::chrono::milliseconds>(
                   until - std::chrono::steady_clock::now()))) {
            if (f->type == type) return f;
        }
        return std::nullopt;
    }
    // True when the server closed the connection within the timeout (frames are discarded).
    bool closed_by_server(std::chrono::milliseconds timeout = 2s) {
        const auto until = std::chrono::steady_clock::now() + timeout;
        while (!eof_)
            if (!read_some(until)) return eof_;
        return true;
    }

  private:
    bool read_some(std::chrono::steady_clock::time_point until) {
        bool done = false;
        socket_.async_read_some(asio::buffer(buffer_),
                                [&](const asio::error_code& ec, std::size_t n) {
                                    done = true;
                                    if (ec == asio::error::operation_aborted) return;
                                    if (ec)
                                        eof_ = true;
                                    else
                                        decoder_.feed(std::span(buffer_.data(), n));
                                });
        io_.restart();
        io_.run_until(until);
        if (!done) {
            socket_.cancel();
            io_.restart();
            io_.run();
            return false;
        }
        return true;
    }

    asio::io_context io_;
    asio::ip::tcp::socket socket_;
    FrameDecoder decoder_{kMaxPayloadBytes};
    std::array<std::uint8_t, 65536> buffer_;
    bool eof_ = false;
};

}  // namespace volpaint::protocol::testing
