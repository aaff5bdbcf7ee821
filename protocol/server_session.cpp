#include "protocol/server_session.h"

#include <algorithm>
#include <cstring>

#include "common/volume/volume_hash.h"
#include "protocol/log_text.h"
#include "protocol/token.h"

namespace volpaint::protocol {

namespace {

std::string describe_peer(const asio::ip::tcp::socket& socket) {
    asio::error_code ec;
    const auto ep = socket.remote_endpoint(ec);
    if (ec) return "unknown peer";
    return HostPort{ep.address().to_string(), ep.port()}.to_string();
}

bool on_loopback(const asio::ip::tcp::socket& socket) {
    asio::error_code ec;
    const auto ep = socket.remote_endpoint(ec);
    return !ec && ep.address().is_loopback();
}

std::string peer_address(const asio::ip::tcp::socket& socket) {
    asio::error_code ec;
    const auto ep = socket.remote_endpoint(ec);
    return ec ? std::string("unknown") : ep.address().to_string();
}

constexpr std::size_t kMaxClientNameInLog = 64;

std::string ms(std::chrono::milliseconds d) {
    return std::to_string(d.count()) + " ms";
}

}  // namespace

ServerSession::ServerSession(ByteStream stream, ServerState& state, SessionEvents& events)
    : stream_(std::move(stream)),
      state_(state),
      events_(events),
      address_(peer_address(stream_.tcp())),
      peer_(describe_peer(stream_.tcp())),
      secured_(stream_.tls() == nullptr),
      hello_timer_(stream_.tcp().get_executor()),
      deadline_(stream_.tcp().get_executor()),
      write_timer_(stream_.tcp().get_executor()),
      keepalive_timer_(stream_.tcp().get_executor()),
      compress_bricks_(state.options.compress_bricks_on_loopback || !on_loopback(stream_.tcp())) {
    asio::error_code ignored;
    stream_.tcp().set_option(asio::ip::tcp::no_delay(true), ignored);  // small frames, low latency
}

void ServerSession::start() {
    arm_deadline(state_.options.handshake_timeout, ErrorCode::HandshakeTimeout,
                 "no HELLO within " + ms(state_.options.handshake_timeout));
    secure();
    read_more();
}

void ServerSession::refuse(ErrorCode code, const std::string& reason) {
    if (securing_) {  // mid TLS handshake there is no channel to say why on: just close
        log("protocol server: dropping " + peer_ + " during its TLS handshake: " + reason);
        state_.counters.refused++;
        return close();
    }
    secure();     // a refusal is written once the peer can read it
    read_more();  // drains whatever the peer sends while it reads the refusal
    fail(code, reason);
}

void ServerSession::secure() {
    if (secured_ || securing_) return;
    securing_ = true;
    stream_.tls()->async_handshake(
        asio::ssl::stream_base::server,
        [self = shared_from_this()](const asio::error_code& ec) { self->on_secured(ec); });
}

void ServerSession::on_secured(const asio::error_code& ec) {
    securing_ = false;
    if (phase_ == Phase::Closed) return;
    if (ec) {
        state_.counters.tls_failures++;
        const auto began_as_tls = stream_.peer_began_as_tls();
        const std::string hint = began_as_tls && *began_as_tls
                                     ? ""  // it spoke TLS: the hint would mislead
                                     : " (a renderer without TLS? it needs --tls on)";
        log("protocol server: TLS handshake with " + peer_ + " failed: " + log_safe(ec.message()) +
            hint);
        return close();
    }
    secured_ = true;
    read_more();
    pump();
}

void ServerSession::stop() {
    close();
}

void ServerSession::arm_deadline(std::chrono::milliseconds after, ErrorCode code,
                                 const std::string& reason) {
    deadline_.expires_after(after);
    deadline_.async_wait([self = shared_from_this(), code, reason](const asio::error_code& ec) {
        if (ec || self->phase_ == Phase::Closed) return;
        if (self->phase_ == Phase::Closing) return self->close();  // linger over
        if (!self->secured_) {
            self->log("protocol server: dropping " + self->peer_ + ": no TLS handshake within " +
                      ms(self->state_.options.handshake_timeout));
            self->state_.counters.refused++;
            return self->close();
        }
        self->fail(code, reason);
    });
}

void ServerSession::log(const std::string& line) {
    state_.peer_log(address_, line);
}

void ServerSession::read_more() {
    if (phase_ == Phase::Closed || reading_ || !secured_) return;
    reading_ = true;
    stream_.async_read_some(asio::buffer(read_buffer_),
                            [self = shared_from_this()](const asio::error_code& ec, std::size_t n) {
                                self->reading_ = false;
                                self->on_read(ec, n);
                            });
}

void ServerSession::on_read(const asio::error_code& ec, std::size_t n) {
    if (phase_ == Phase::Closed) return;
    if (phase_ == Phase::Closing) {  // draining until the peer has read our ERROR
        if (!ec) return read_more();
        if (!writing_ && !error_frame_) close();  // else the write or the linger ends it
        return;
    }
    if (ec == asio::error::eof && decoder_.mid_frame())
        return fail(
            ErrorCode::TruncatedFrame,
            "connection ended " + std::to_string(decoder_.buffered()) + " bytes into a frame");
    if (ec) return close();
    try {
        decoder_.feed(std::span(read_buffer_.data(), n));
    } catch (const ProtocolError& e) {
        fail(e.code(), e.what());
    }
    consume();
}

void ServerSession::consume() {
    try {
        while (phase_ != Phase::Closing && phase_ != Phase::Closed && !held_hello_) {
            auto frame = decoder_.next();
            if (!frame) break;
            handle(*frame);
        }
    } catch (const ProtocolError& e) {
        fail(e.code(), e.what());
    }
    // A held HELLO pauses reading, so a peer in back-off cannot pile frames up in the decoder.
    // In Closing, reads drain: closing with unread input would reset the ERROR away.
    if (!held_hello_) read_more();
}

void ServerSession::handle(const Frame& frame) {
    if (frame.version != kProtocolVersion)
        return fail(ErrorCode::VersionMismatch,
                    "peer speaks protocol version " + std::to_string(frame.version) +
                        ", this server speaks version " + std::to_string(kProtocolVersion));
    if (!is_known(static_cast<std::uint16_t>(frame.type)))
        return fail(ErrorCode::UnknownType,
                    "unknown message type " + std::to_string(static_cast<unsigned>(frame.type)));
    if (phase_ == Phase::Handshake) {
        if (frame.type != MessageType::Hello)
            return fail(ErrorCode::ExpectedHello,
                        "the first frame must be HELLO, got " + to_string(frame.type));
        return handle_hello(frame);
    }
    arm_deadline(state_.options.idle_timeout, ErrorCode::IdleTimeout,
                 "no request within " + ms(state_.options.idle_timeout));
    switch (frame.type) {
        case MessageType::GetWeights:
            return handle_get_weights(decode_get_weights(frame));
        case MessageType::VolumeRequest:
            return handle_volume_request(decode_volume_request(frame));
        case MessageType::BrickRequest:
            return handle_brick_request(decode_brick_request(frame));
        case MessageType::Error: {
            const auto e = decode_error(frame);
            log("protocol server: " + peer_ + " reported " + log_safe(e.code, 40) + ": " +
                log_safe(e.reason));
            if (e.fatal) close();
            return;
        }
        case MessageType::Hello:
            return fail(ErrorCode::BadRequest, "a second HELLO");
        default:
            return fail(ErrorCode::BadRequest, to_string(frame.type) + " is a server message");
    }
}

void ServerSession::handle_hello(const Frame& frame) {
    Hello hello = decode_hello(frame);
    if (state_.options.token.empty()) return accept_hello(hello);
    held_hello_ = std::move(hello);
    check_token();
}

void ServerSession::check_token() {
    const auto now = std::chrono::steady_clock::now();
    const auto at = state_.peers.token_check_at(address_, now);
    if (now < at) {  // this address, or all together, failed recently: compare later
        if (!hello_deadline_rearmed_) {  // bounds the wait behind other held HELLOs, too
            hello_deadline_rearmed_ = true;
            arm_deadline(state_.options.handshake_timeout, ErrorCode::Unauthorized,
                         "token not checked within " + ms(state_.options.handshake_timeout) +
                             ": too many wrong tokens from this address or from all, try "
                             "again later");
        }
        hello_timer_.expires_at(at);
        hello_timer_.async_wait([self = shared_from_this()](const asio::error_code& ec) {
            if (ec || self->phase_ != Phase::Handshake || !self->held_hello_) return;
            self->check_token();  // again: another connection may have failed meanwhile
            self->consume();
        });
        return;
    }
    const Hello hello = std::move(*held_hello_);
    held_hello_.reset();
    if (hello.token.empty() || !tokens_equal(state_.options.token, hello.token)) {
        if (state_.peers.token_failed(address_, now)) {
            const auto& l = state_.options.peer_limits;
            // Once until the budget is full again: the guesser may have thousands of addresses.
            state_.log("protocol server: wrong tokens from all addresses over the budget (" +
                       std::to_string(int(l.guess_burst)) + " at once, " +
                       std::to_string(int(l.guesses_per_second)) +
                       " a second): every token now waits its turn (last from " + address_ + ")");
        }
        state_.counters.token_failures++;
        return fail(ErrorCode::Unauthorized,
                    hello.token.empty() ? "this server requires a token (--token)" : "wrong token");
    }
    state_.peers.token_accepted(address_, now);
    accept_hello(hello);
}

void ServerSession::accept_hello(const Hello& hello) {
    if (!events_.admit(*this))
        return fail(
            ErrorCode::ServerFull,
            "server already serves " + std::to_string(state_.options.max_clients) + " clients");
    phase_ = Phase::Ready;
    peer_ += " (" + log_safe(hello.client, kMaxClientNameInLog) + ")";
    state_.counters.handshakes++;
    welcome_or_notice_ = encode(Welcome{state_.options.name, !state_.options.token.empty()});
    arm_deadline(state_.options.idle_timeout, ErrorCode::IdleTimeout,
                 "no request within " + ms(state_.options.idle_timeout));
    pump();
}

void ServerSession::handle_get_weights(std::uint64_t held) {
    held_generation_ = held;
    keepalive_due_ = false;
    keepalive_timer_.expires_after(state_.options.keepalive);
    keepalive_timer_.async_wait([self = shared_from_this()](const asio::error_code& ec) {
        if (ec || !self->held_generation_) return;
        self->keepalive_due_ = true;
        self->pump();
    });
    pump();
}

void ServerSession::handle_volume_request(const VolumeRequest& request) {
    auto volume = state_.volume.load();
    if (!volume) return notice(ErrorCode::VolumeUnavailable, "this server holds no volume");
    if (volume->hash != request.hash)
        return notice(ErrorCode::VolumeUnavailable,
                      "this server holds volume " + format_volume_hash(volume->hash) + ", not " +
                          format_volume_hash(request.hash));
    if (request.offset > volume->bytes())
        return fail(ErrorCode::BadRequest,
                    "VOLUME_REQUEST offset " + std::to_string(request.offset) +
                        " is past the end of " + std::to_string(volume->bytes()) + " bytes");
    const std::uint64_t left = volume->bytes() - request.offset;
    const std::uint64_t end =
        request.offset + (request.length == 0 ? left : std::min(left, request.length));
    cursor_ = VolumeCursor{volume, request.offset, end};
    if (end == request.offset) cursor_.reset();  // nothing wanted: cancels a running fetch
    pump();
}

std::string ServerSession::off_grid(const SourceDescription& source, const WireBrick& brick) const {
    const auto levels = source.layout.levels.size();
    if (std::size_t(brick.level) >= levels)
        return "BRICK_REQUEST for level " + std::to_string(brick.level) + ", the source has " +
               std::to_string(levels);
    const std::uint64_t count = source.brick_count(brick.level);
    if (brick.index >= count)
        return "BRICK_REQUEST for brick " + std::to_string(brick.index) + " of level " +
               std::to_string(brick.level) + ", which has " + std::to_string(count) + " bricks";
    return {};
}

// Replaces the queue. A brick already written on this connection is in the client's hands or on
// its way, so only one asked for `again` (its hash failed) is written twice: a client that
// re-sends its whole list whenever its priorities change costs no duplicate bytes.
void ServerSession::handle_brick_request(const BrickRequest& request) {
    auto source = state_.source.load();
    if (!source || source->description.empty())
        return notice(ErrorCode::VolumeUnavailable, "this server serves no bricks");
    if (source->description.id != request.source)
        return notice(ErrorCode::VolumeUnavailable,
                      "this server serves source " + format_volume_hash(source->description.id) +
                          ", not " + format_volume_hash(request.source));
    for (const auto& want : request.bricks)
        if (auto why = off_grid(source->description, want.brick); !why.empty())
            return fail(ErrorCode::BadRequest, why);
    BrickQueue queue{source, {}};
    std::unordered_set<std::uint64_t> queued;
    for (const auto& want : request.bricks) {
        const std::uint64_t key = pack(want.brick);
        if (want.again) bricks_written_.erase(key);
        if (bricks_written_.count(key) || !queued.insert(key).second) continue;
        queue.bricks.push_back(want.brick);
    }
    bricks_ = std::move(queue);
    if (bricks_->bricks.empty()) bricks_.reset();
    pump();
}

void ServerSession::fail(ErrorCode code, const std::string& reason) {
    if (phase_ == Phase::Closing || phase_ == Phase::Closed) return;
    // Parsers quote the peer's bytes in their reasons, so the reason is peer text too.
    log("protocol server: refusing " + peer_ + ": " + to_string(code) + ": " +
        log_safe(reason, 2 * kMaxPeerTextInLog));
    state_.counters.refused++;
    if (phase_ == Phase::Handshake) events_.left_handshake(*this);
    phase_ = Phase::Closing;
    held_hello_.reset();
    hello_timer_.cancel();
    error_frame_ = encode(ErrorMessage{to_string(code), reason, true});
    cursor_.reset();
    bricks_.reset();
    held_generation_.reset();
    keepalive_timer_.cancel();
    deadline_.cancel();
    // Before its TLS handshake the peer cannot read the ERROR yet: bound how long it may take.
    if (!secured_) arm_deadline(state_.options.handshake_timeout, code, reason);
    pump();
}

void ServerSession::notice(ErrorCode code, const std::string& reason) {
    welcome_or_notice_ = encode(ErrorMessage{to_string(code), reason, false});
    pump();
}

void ServerSession::pump() {
    if (writing_ || phase_ == Phase::Closed || !secured_) return;
    write_next();
}

bool ServerSession::write_next() {
    if (error_frame_) {
        close_after_write_ = true;
        write_owned(std::move(*error_frame_));
        error_frame_.reset();
        return true;
    }
    if (phase_ != Phase::Ready) return false;
    if (welcome_or_notice_) {
        write_owned(std::move(*welcome_or_notice_));
        welcome_or_notice_.reset();
        return true;
    }
    if (auto scene = state_.scene.load(); scene && scene->sequence != scene_sent_) {
        scene_sent_ = scene->sequence;
        write_shared(scene->frame);
        return true;
    }
    if (auto source = state_.source.load(); source && source->sequence != source_sent_) {
        source_sent_ = source->sequence;
        write_shared(source->frame);
        return true;
    }
    if (write_weights_if_due()) return true;
    if (bricks_) {
        write_brick();
        return true;
    }
    if (cursor_) {
        write_chunk();
        return true;
    }
    return false;
}

bool ServerSession::write_weights_if_due() {
    if (!held_generation_) return false;
    auto weights = state_.weights.load();
    // Not ">": a client that reconnects to a restarted server may hold a larger generation.
    if (weights && weights->generation != *held_generation_) {
        held_generation_.reset();
        keepalive_timer_.cancel();
        state_.counters.weights_sent++;
        write_shared(weights->frame);
        return true;
    }
    if (keepalive_due_) {
        held_generation_.reset();
        keepalive_due_ = false;
        write_owned(encode_not_modified(weights ? weights->generation : 0));
        return true;
    }
    return false;
}

void ServerSession::write_chunk() {
    VolumeCursor& c = *cursor_;
    const std::uint64_t chunk_cap =
        std::clamp<std::uint64_t>(state_.options.volume_chunk_bytes, 1, kMaxChunkBytes);
    const std::uint64_t n = std::min(chunk_cap, c.end - c.offset);
    const VolumeChunk chunk{c.volume->hash, c.offset, c.volume->bytes(),
                            c.volume->float_bytes(c.offset, n, chunk_body_)};
    const auto header = encode_header(MessageType::VolumeChunk, kVolumeChunkHeaderBytes + n,
                                      volume_chunk_crc(chunk));
    const auto fields = encode_chunk_fields(chunk);
    std::memcpy(chunk_head_.data(), header.data(), kHeaderBytes);
    std::memcpy(chunk_head_.data() + kHeaderBytes, fields.data(), fields.size());
    out_volume_ = c.volume;
    state_.counters.volume_bytes_sent += n;
    c.offset += n;
    if (c.offset == c.end) cursor_.reset();
    const std::array<asio::const_buffer, 2> buffers{asio::buffer(chunk_head_),
                                                    asio::buffer(chunk.bytes.data(), n)};
    start_write(buffers);
}

std::vector<std::uint8_t> ServerSession::brick_frame(const SourceSnapshot& source,
                                                     const WireBrick& brick) {
    const SourceDescription& d = source.description;
    const BrickGrid grid = d.grid(brick.level);
    const VoxelBox box = grid.box(grid.unlinear(std::int64_t(brick.index)));
    const std::size_t bytes = std::size_t(box.count()) * voxel_bytes(d.layout);
    std::vector<std::uint8_t> frame(kBrickDataOffset + bytes);  // read into it: no copy when raw
    const auto raw = std::span(frame).subspan(kBrickDataOffset);
    BrickMessage m{d.id, brick, BrickEncoding::Raw, std::uint32_t(bytes), 0, {}};
    try {
        source.source->read(brick.level, box, std::as_writable_bytes(raw));
    } catch (const std::exception& e) {  // a disk error is the renderer's news, not our end
        const std::string reason = e.what();
        log("protocol server: cannot read brick " + std::to_string(brick.index) + " of level " +
            std::to_string(brick.level) + " for " + peer_ + ": " + log_safe(reason));
        m.encoding = BrickEncoding::Unreadable;
        m.data = std::span(reinterpret_cast<const std::uint8_t*>(reason.data()), reason.size());
        return encode(m);
    }
    m.hash = xxh64(raw);
    if (state_.bricks_to_corrupt > 0) {  // a test's fault: after hashing, as a bad cache would
        --state_.bricks_to_corrupt;
        raw[raw.size() / 2] ^= 0x01;
    }
    if (compress_bricks_)
        if (auto deflated = state_.brick_encoder.deflate(raw)) {
            m.encoding = BrickEncoding::Deflate;
            m.data = *deflated;
            return encode(m);
        }
    seal_brick_frame(m, frame);
    return frame;
}

void ServerSession::write_brick() {
    BrickQueue& q = *bricks_;
    const WireBrick brick = q.bricks.front();
    q.bricks.pop_front();
    auto frame = brick_frame(*q.source, brick);
    if (q.bricks.empty()) bricks_.reset();
    bricks_written_.insert(pack(brick));
    state_.counters.bricks_sent++;
    state_.counters.brick_bytes_sent += frame.size() - kHeaderBytes;
    if (state_.bricks_until_drop > 0 && --state_.bricks_until_drop == 0) drop_after_write_ = true;
    write_owned(std::move(frame));
}

void ServerSession::write_owned(std::vector<std::uint8_t> frame) {
    out_owned_ = std::move(frame);
    start_write(asio::buffer(out_owned_));
}

void ServerSession::write_shared(SharedBytes frame) {
    out_shared_ = std::move(frame);
    start_write(asio::buffer(*out_shared_));
}

template <typename Buffers>
void ServerSession::start_write(const Buffers& buffers) {
    writing_ = true;
    write_timer_.expires_after(state_.options.write_timeout);
    write_timer_.async_wait([self = shared_from_this()](const asio::error_code& ec) {
        if (ec || !self->writing_ || self->phase_ == Phase::Closed) return;
        self->state_.counters.write_timeouts++;
        self->log("protocol server: dropping " + self->peer_ + ": it took no data for " +
                  ms(self->state_.options.write_timeout));
        self->close();
    });
    stream_.async_write(buffers,
                        [self = shared_from_this()](const asio::error_code& ec, std::size_t) {
                            self->on_written(ec);
                        });
}

void ServerSession::on_written(const asio::error_code& ec) {
    writing_ = false;
    write_timer_.cancel();
    out_shared_.reset();
    out_volume_.reset();
    if (phase_ == Phase::Closed) return;
    if (ec) return close();
    if (drop_after_write_) {  // a test's lost connection: the frames written still arrive
        phase_ = Phase::Closing;
        bricks_.reset();
        cursor_.reset();
        held_generation_.reset();
        keepalive_timer_.cancel();
        close_after_write_ = true;
    }
    if (close_after_write_) {
        // FIN after the ERROR, then wait (draining reads) so the peer can read it before a reset.
        // Over TLS too: the ERROR is the goodbye, so no close_notify round trip is waited for.
        asio::error_code ignored;
        stream_.tcp().shutdown(asio::ip::tcp::socket::shutdown_send, ignored);
        arm_deadline(state_.options.linger, ErrorCode::Remote, "");
        return;
    }
    pump();
}

void ServerSession::close() {
    if (phase_ == Phase::Closed) return;
    phase_ = Phase::Closed;
    asio::error_code ignored;
    held_hello_.reset();
    hello_timer_.cancel();
    deadline_.cancel();
    write_timer_.cancel();
    keepalive_timer_.cancel();
    stream_.tcp().close(ignored);
    events_.closed(*this);
}

}  // namespace volpaint::protocol
