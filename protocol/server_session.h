#pragma once
// One client connection on the server thread. It never queues frames: when the socket is free it
// picks the most urgent thing still true (error, welcome, scene, newest weights, keep-alive,
// next volume chunk), so its backlog is bounded by construction and is always the newest state.
// Internal to the protocol library; every member runs on the server's io_context thread.
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <asio.hpp>

#include "protocol/frame_decoder.h"
#include "protocol/messages.h"
#include "protocol/server_state.h"

namespace volpaint::protocol {

class ServerSession : public std::enable_shared_from_this<ServerSession> {
  public:
    using OnClosed = std::function<void(ServerSession*)>;
    ServerSession(asio::ip::tcp::socket socket, ServerState& state, OnClosed on_closed);

    void start();
    void refuse(ErrorCode code, const std::string& reason);  // ERROR, then close
    void pump();                                             // something new may be due
    void stop();                                             // close now
    bool closed() const { return phase_ == Phase::Closed; }

  private:
    enum class Phase { Handshake, Ready, Closing, Closed };
    struct VolumeCursor {
        std::shared_ptr<const VolumeSnapshot> volume;
        std::uint64_t offset = 0, end = 0;
    };

    void read_more();
    void on_read(const asio::error_code& ec, std::size_t n);
    void handle(const Frame& frame);
    void handle_hello(const Frame& frame);
    void handle_get_weights(std::uint64_t held);
    void handle_volume_request(const VolumeRequest& request);
    void fail(ErrorCode code, const std::string& reason);
    void notice(ErrorCode code, const std::string& reason);  // non-fatal ERROR
    void arm_deadline(std::chrono::milliseconds after, ErrorCode code, const std::string& reason);

    bool write_next();
    bool write_weights_if_due();
    void write_chunk();
    void write_owned(std::vector<std::uint8_t> frame);
    void write_shared(SharedBytes frame);
    template <typename Buffers>
    void start_write(const Buffers& buffers);
    void on_written(const asio::error_code& ec);
    void close();

    asio::ip::tcp::socket socket_;
    ServerState& state_;
    OnClosed on_closed_;
    std::string peer_;
    Phase phase_ = Phase::Handshake;
    FrameDecoder decoder_{kMaxClientPayloadBytes};
    std::array<std::uint8_t, 4096> read_buffer_;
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

    // Kept alive while a write is in flight.
    bool writing_ = false;
    bool close_after_write_ = false;
    std::vector<std::uint8_t> out_owned_;
    SharedBytes out_shared_;
    std::shared_ptr<const VolumeSnapshot> out_volume_;
    std::array<std::uint8_t, kHeaderBytes + kVolumeChunkHeaderBytes> chunk_head_{};
};

}  // namespace volpaint::protocol
