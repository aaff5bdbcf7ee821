#pragma once
// One client connection on the server thread. It never queues frames: when the socket is free it
// picks the most urgent thing still true (error, welcome, scene, source, newest weights,
// keep-alive, next brick, next volume chunk), so its backlog is bounded by construction and is
// always the newest state.
// Internal to the protocol library; every member runs on the server's io_context thread.
//
// States:
//   Handshake  accepted, waiting for HELLO (handshake_timeout). Over TLS the TLS handshake comes
//              first, within the same deadline; until it is done nothing is read or written
//              (a peer that fails it is closed with a log line: it cannot be told anything). Counts
//              against the server's handshake budgets (max_handshakes, max_handshakes_per_address);
//              the server may drop it, oldest first, to make room for a newer connection. A HELLO
//              whose token must wait out its address's back-off is held: no further bytes are read
//              until the token has been compared (timer, never a blocking wait).
//   Ready      HELLO accepted; counts against max_clients. Requests re-arm idle_timeout.
//   Closing    a fatal ERROR is queued or written; input is drained for linger, then Closed.
//   Closed     socket closed; the server forgets the session.
// Limits: one read buffer (4 KiB), the decoder's kMaxClientPayloadBytes, one pending item of
// each kind to write (see below), one write in flight (write_timeout), a brick queue of at most
// kMaxBricksPerRequest (each request replaces it), and the set of bricks written on this
// connection (8 bytes each: a brick is 64^3 voxels, so at most a ten-thousandth of what was sent).
// What a peer sends reaches the log only through log_safe() and its address's line budget
// (ServerState::peer_log).
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <asio.hpp>

#include "protocol/brick_messages.h"
#include "protocol/byte_stream.h"
#include "protocol/frame_decoder.h"
#include "protocol/messages.h"
#include "protocol/server_state.h"

namespace volpaint::protocol {

class ServerSession;

// What a session tells the server that owns the budgets.
class SessionEvents {
  public:
    virtual bool admit(ServerSession& s) = 0;           // HELLO accepted; false: max_clients full
    virtual void left_handshake(ServerSession& s) = 0;  // refused before its HELLO was accepted
    virtual void closed(ServerSession& s) = 0;

  protected:
    ~SessionEvents() = default;
};

class ServerSession : public std::enable_shared_from_this<ServerSession> {
  public:
    ServerSession(ByteStream stream, ServerState& state, SessionEvents& events);

    void start();
    void refuse(ErrorCode code, const std::string& reason);  // ERROR, then close
    void pump();                                             // something new may be due
    void stop();                                             // close now
    bool closed() const { return phase_ == Phase::Closed; }
    const std::string& address() const { return address_; }  // source IP, the budgets' key

  private:
    enum class Phase { Handshake, Ready, Closing, Closed };
    struct VolumeCursor {
        std::shared_ptr<const VolumeSnapshot> volume;
        std::uint64_t offset = 0, end = 0;
    };

    void secure();  // the TLS handshake, once; plain TCP is secured from the start
    void on_secured(const asio::error_code& ec);
    void read_more();
    void on_read(const asio::error_code& ec, std::size_t n);
    void consume();  // handles decoded frames, then reads on unless a HELLO is held
    void handle(const Frame& frame);
    void handle_hello(const Frame& frame);
    void check_token();  // of held_hello_, once its address's back-off allows
    void accept_hello(const Hello& hello);
    void log(const std::string& line);
    void handle_get_weights(std::uint64_t held);
    void handle_volume_request(const VolumeRequest& request);
    void handle_brick_request(const BrickRequest& request);
    // Why the brick lies outside the source's grid, or "" when it is on it.
    std::string off_grid(const SourceDescription& source, const WireBrick& brick) const;
    void fail(ErrorCode code, const std::string& reason);
    void notice(ErrorCode code, const std::string& reason);  // non-fatal ERROR
    void arm_deadline(std::chrono::milliseconds after, ErrorCode code, const std::string& reason);

    bool write_next();
    bool write_weights_if_due();
    void write_chunk();
    void write_brick();
    // The brick's frame: its voxels read, hashed, encoded; or Unreadable with the reason.
    std::vector<std::uint8_t> brick_frame(const SourceSnapshot& source, const WireBrick& brick);
    void write_owned(std::vector<std::uint8_t> frame);
    void write_shared(SharedBytes frame);
    template <typename Buffers>
    void start_write(const Buffers& buffers);
    void on_written(const asio::error_code& ec);
    void close();

    ByteStream stream_;
    ServerState& state_;
    SessionEvents& events_;
    std::string address_;
    std::string peer_;  // for the log: address:port, then " (name)" after HELLO
    Phase phase_ = Phase::Handshake;
    bool secured_ = false, securing_ = false;
    FrameDecoder decoder_{kMaxClientPayloadBytes};
    std::array<std::uint8_t, 4096> read_buffer_;
    bool reading_ = false;
    std::optional<Hello> held_hello_;  // waits for its address's token back-off
    bool hello_deadline_rearmed_ = false;
    asio::steady_timer hello_timer_;
    asio::steady_timer deadline_;
    asio::steady_timer write_timer_;
    asio::steady_timer keepalive_timer_;

    // What is due, highest priority first.
    std::optional<std::vector<std::uint8_t>> error_frame_;  // fatal: closes after writing
    std::optional<std::vector<std::uint8_t>> welcome_or_notice_;
    std::uint64_t scene_sent_ = 0;
    std::optional<std::uint64_t> held_generation_;  // a GET_WEIGHTS waits for something newer
    bool keepalive_due_ = false;
    std::optional<VolumeCursor> cursor_;
    std::uint64_t source_sent_ = 0;
    struct BrickQueue {
        std::shared_ptr<const SourceSnapshot> source;  // the one asked for, kept while queued
        std::deque<WireBrick> bricks;                  // most urgent first
    };
    std::optional<BrickQueue> bricks_;
    std::unordered_set<std::uint64_t> bricks_written_;  // pack(): a plain request skips these
    bool drop_after_write_ = false;                     // ServerTestHooks::drop_after_bricks
    bool compress_bricks_ = true;                       // a peer on another host (or told to)

    // Kept alive while a write is in flight.
    bool writing_ = false;
    bool close_after_write_ = false;
    std::vector<std::uint8_t> out_owned_;
    SharedBytes out_shared_;
    std::shared_ptr<const VolumeSnapshot> out_volume_;
    std::array<std::uint8_t, kHeaderBytes + kVolumeChunkHeaderBytes> chunk_head_{};
    std::vector<std::uint8_t>
        chunk_body_;  // a chunk widened to float32 (stored types other than it)
};

}  // namespace volpaint::protocol
