#pragma once
// The renderer's connection to one trainer, across reconnects, driven by Client::poll() on the
// render thread (Client is its public face). Internal to the protocol library; the server's side
// of the same conversation is protocol/server_session.h.
//
//            Client()                                  state(): CONNECTING the first time,
//               |                                               RECONNECTING after a loss
//               v
//   +---> begin_connect ---> resolve ---> connect ---> [TLS handshake, ---> send HELLO,
//   |                     (names only)                  certificate judged]  GET_WEIGHTS(0)
//   |                                                          |
//   |                                                  the server's HELLO
//   |                                                          v
//   |                         +----------------------> CONNECTED <-- SCENE, WEIGHTS and
//   |                         | heard again                |         NOT_MODIFIED: each
//   |                         |                silent for  |         answer asks again
//   |                         |                stale_after v         with GET_WEIGHTS(g)
//   |                         +------------------------- STALE
//   |
//   |   back-off timer, 100 ms doubling
//   +-- to backoff_max, +-20 % jitter <--- RECONNECTING <--- lose(reason): from any state
//                                                            above, on any failure below
//
// The back-off starts again from backoff_initial only once a connection has stayed up for
// backoff_reset_after (good_timer_), not when HELLO is answered: a trainer that is accepted and
// then refused at once is retried ever more slowly.
//
// Failures: resolve or connect failed, a TLS handshake failed or the certificate was not the
// trainer's (then the token is never sent), no HELLO within connect_timeout, a read or write error,
// a broken frame, a fatal ERROR, nothing heard for dead_after. lose() bumps the epoch, so every
// handler still queued for the old socket returns at once. Weights, scene and a volume fetch are
// kept across connections; a fetch resumes from the bytes held.
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <asio.hpp>

#include "common/learning/weight_set.h"
#include "protocol/brick_fetch.h"
#include "protocol/byte_stream.h"
#include "protocol/client_options.h"
#include "protocol/client_status.h"
#include "protocol/frame_decoder.h"
#include "protocol/messages.h"
#include "protocol/scene.h"
#include "protocol/volume_fetch.h"

namespace volpaint::protocol {

class ClientConnection : public std::enable_shared_from_this<ClientConnection> {
  public:
    ClientConnection(asio::io_context& io, ClientOptions options);
    ~ClientConnection();

    void start();  // begins the first connection (needs a shared_ptr owner: handlers hold weak)
    void poll();   // runs ready handlers for at most poll_budget, then updates state()
    void fetch_volume();
    // Before start(): this connection fetches bricks into `store` (protocol/remote_source.h).
    void attach_bricks(std::shared_ptr<BrickStore> store);
    void bricks_wanted();  // the store's wanted lists changed: a request may be due

    ClientState state() const { return state_; }
    const std::string& last_error() const { return last_error_; }
    const std::string& server_name() const { return server_name_; }
    const ClientCounters& counters() const { return counters_; }
    const std::vector<WeightSet>& weights() const { return weights_; }
    std::uint64_t generation() const { return generation_; }
    bool take_weights_changed() { return std::exchange(weights_changed_, false); }
    const std::optional<Scene>& scene() const { return scene_; }
    std::optional<SceneChange> take_scene_change() { return std::exchange(scene_change_, {}); }
    const VolumeFetch& volume_fetch() const { return fetch_; }
    const std::optional<SourceDescription>& source() const { return source_; }

  private:
    using Clock = std::chrono::steady_clock;

    template <typename F>
    auto guarded(F f);
    std::string server_text() const;

    void begin_connect();
    void connect_to(std::vector<asio::ip::tcp::endpoint> endpoints);
    void on_connected();
    void on_tls_handshake(const asio::error_code& ec);
    void on_secured();  // TLS done and trusted, or plain TCP: the conversation starts
    void read_more();
    void on_read(const asio::error_code& ec, std::size_t n);
    void handle(const Frame& frame);
    void on_welcome(const Welcome& welcome);
    void on_scene(Scene scene);
    void on_weights(WeightsMessage message);
    void on_error(const ErrorMessage& error);
    void request_volume();
    void start_fetch();
    void on_volume_chunk(const VolumeChunk& chunk);
    void on_source(const SourceDescription& source);
    void on_brick(const BrickMessage& brick, std::size_t payload_bytes);
    void note(const std::string& line);  // options_.log, else standard error
    std::string weights_misfit(const WeightsMessage& message) const;
    void send(std::vector<std::uint8_t> frame);
    void write_next();
    void update_liveness();
    void drop_socket();
    void lose(const std::string& reason, bool already_reported = false);

    asio::io_context& io_;
    ClientOptions options_;
    std::unique_ptr<asio::ssl::context> tls_context_;  // with options_.tls.enabled
    // One per connection attempt; every handler of that attempt holds it (guarded()), since an
    // SSL stream must outlive the operations in flight on it.
    std::shared_ptr<ByteStream> stream_;
    asio::ip::tcp::resolver resolver_;
    asio::steady_timer connect_timer_, backoff_timer_, good_timer_;
    std::chrono::milliseconds backoff_;
    std::mt19937 jitter_;
    std::uint64_t epoch_ = 0;  // one per connection attempt; stale handlers compare it
    bool welcomed_ = false;

    // What the renderer reads; kept across connections.
    ClientState state_ = ClientState::Connecting;
    std::string last_error_, server_name_;
    ClientCounters counters_;
    std::vector<WeightSet> weights_;
    std::uint64_t generation_ = 0;
    bool weights_changed_ = false;
    std::optional<Scene> scene_;
    std::optional<SceneChange> scene_change_;
    VolumeFetch fetch_;  // with which request the server still owes an answer to
    std::optional<SourceDescription> source_;  // the server's newest SOURCE
    std::unique_ptr<BrickFetch> bricks_;       // only on a RemoteSource's connection

    // This connection's bytes.
    FrameDecoder decoder_{kMaxPayloadBytes};
    static constexpr std::size_t kLargeReadBytes = 256u << 10;
    std::vector<std::uint8_t> read_buffer_ = std::vector<std::uint8_t>(4096);
    std::deque<std::vector<std::uint8_t>> outgoing_;  // HELLO, GET_WEIGHTS, VOLUME_REQUEST only
    bool writing_ = false;
    std::uint64_t bytes_this_connection_ = 0;
    Clock::time_point last_heard_ = Clock::now();
};

}  // namespace volpaint::protocol
