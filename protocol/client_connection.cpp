#include "protocol/client_connection.h"

#include <algorithm>
#include <utility>

#include "common/base/whole_line.h"
#include "protocol/log_text.h"
#include "protocol/tls.h"

namespace volpaint::protocol {

ClientConnection::ClientConnection(asio::io_context& io, ClientOptions options)
    : io_(io),
      options_(std::move(options)),
      tls_context_(options_.tls.enabled ? make_client_tls_context() : nullptr),
      resolver_(io),
      connect_timer_(io),
      backoff_timer_(io),
      good_timer_(io),
      backoff_(options_.backoff_initial),
      jitter_(std::random_device{}()) {}

ClientConnection::~ClientConnection() {
    drop_socket();
}

void ClientConnection::start() {
    begin_connect();
}

void ClientConnection::poll() {
    if (io_.stopped()) io_.restart();  // poll() stops an io_context that ran out of work
    const auto until = Clock::now() + options_.poll_budget;
    while (io_.poll_one() > 0 && Clock::now() < until) {
    }
    update_liveness();
}

void ClientConnection::fetch_volume() {
    if (!scene_ || scene_->volume.dims.count() <= 0) return;
    const bool held =
        fetch_.progress().state == FetchState::Done && fetch_.identity() == scene_->volume;
    fetch_.follow_scene();
    // A fetch of this volume that failed (hash mismatch, over the memory limit) stays failed, so
    // its reason stays visible; a SCENE naming another volume starts a new one.
    const bool this_volume = fetch_.identity() == scene_->volume;
    if (held || (this_volume && (fetch_.active() || fetch_.failed()))) return;
    start_fetch();
    if (welcomed_ && fetch_.active()) request_volume();
}

void ClientConnection::start_fetch() {
    fetch_.start(scene_->volume, options_.limits.max_volume_bytes);
    if (fetch_.failed()) last_error_ = server_text() + ": volume fetch: " + fetch_.progress().error;
}

// Handlers hold a weak pointer and the connection's epoch: after the Client is gone, or once its
// connection was replaced, they do nothing.
template <typename F>
auto ClientConnection::guarded(F f) {
    return [weak = weak_from_this(), epoch = epoch_, stream = stream_, f](auto&&... args) {
        auto self = weak.lock();
        if (!self || self->epoch_ != epoch) return;
        f(*self, std::forward<decltype(args)>(args)...);
    };
}

std::string ClientConnection::server_text() const {
    return "server " + options_.server.to_string();
}

void ClientConnection::begin_connect() {
    ++epoch_;
    welcomed_ = false;
    decoder_ = FrameDecoder(kMaxPayloadBytes);
    outgoing_.clear();
    writing_ = false;
    bytes_this_connection_ = 0;
    asio::ip::tcp::socket socket(io_);
    stream_ = tls_context_ ? std::make_shared<ByteStream>(std::move(socket), *tls_context_)
                           : std::make_shared<ByteStream>(std::move(socket));
    connect_timer_.expires_after(options_.connect_timeout);
    connect_timer_.async_wait(guarded([](ClientConnection& self, const asio::error_code& ec) {
        if (!ec && !self.welcomed_)
            self.lose("connection not accepted within " +
                      std::to_string(self.options_.connect_timeout.count()) + " ms");
    }));
    asio::error_code ec;
    const auto address = asio::ip::make_address(options_.server.host, ec);
    if (!ec) return connect_to({asio::ip::tcp::endpoint(address, options_.server.port)});
    // A host name: resolved off the render thread by Asio's resolver.
    resolver_.async_resolve(options_.server.host, std::to_string(options_.server.port),
                            guarded([](ClientConnection& self, const asio::error_code& e,
                                       const asio::ip::tcp::resolver::results_type& results) {
                                if (e) return self.lose("cannot resolve host: " + e.message());
                                self.connect_to({results.begin(), results.end()});
                            }));
}

void ClientConnection::connect_to(std::vector<asio::ip::tcp::endpoint> endpoints) {
    asio::async_connect(stream_->tcp(), endpoints,
                        guarded([](ClientConnection& self, const asio::error_code& ec,
                                   const asio::ip::tcp::endpoint&) {
                            if (ec) return self.lose("cannot connect: " + ec.message());
                            self.on_connected();
                        }));
}

void ClientConnection::on_connected() {
    asio::error_code ignored;
    stream_->tcp().set_option(asio::ip::tcp::no_delay(true), ignored);
    if (!stream_->tls()) return on_secured();
    stream_->tls()->async_handshake(asio::ssl::stream_base::client,
                                    guarded([](ClientConnection& self, const asio::error_code& ec) {
                                        self.on_tls_handshake(ec);
                                    }));
}

void ClientConnection::on_tls_handshake(const asio::error_code& ec) {
    if (ec) {
        // A hint only where it fits: a trainer that answered with a TLS record speaks TLS.
        const auto began_as_tls = stream_->peer_began_as_tls();
        const std::string hint =
            !began_as_tls ? " (does the trainer speak TLS? one without it needs --tls off here)"
            : !*began_as_tls
                ? " (the trainer's first bytes are not TLS: one without it needs --tls off here)"
                : "";
        return lose("TLS handshake failed: " + log_safe(ec.message()) + hint);
    }
    const auto verdict = judge_trainer(options_.tls, options_.server.to_string(),
                                       peer_fingerprint(stream_->tls()->native_handle()));
    if (!verdict.trusted) return lose(verdict.message);
    if (!verdict.message.empty()) note(verdict.message);
    on_secured();
}

void ClientConnection::on_secured() {
    last_heard_ = Clock::now();
    send(encode(Hello{options_.name, options_.token}));
    // A new connection holds nothing: the server restarted, or its generations differ.
    send(encode_get_weights(0));
    read_more();
}

void ClientConnection::read_more() {
    stream_->async_read_some(asio::buffer(read_buffer_),
                             guarded([](ClientConnection& self, const asio::error_code& ec,
                                        std::size_t n) { self.on_read(ec, n); }));
}

void ClientConnection::on_read(const asio::error_code& ec, std::size_t n) {
    if (ec) {
        const std::string where = decoder_.mid_frame() ? " in the middle of a frame" : "";
        // Over TLS a close without close_notify (how a trainer ends after its ERROR) is
        // "stream truncated": the same event as a TCP FIN.
        const bool closed = ec == asio::error::eof || ec == asio::ssl::error::stream_truncated;
        // A TLS trainer ends a plain connection at its first bytes, without a word.
        const std::string hint = bytes_this_connection_ == 0 && !stream_->tls()
                                     ? " before answering (does it require TLS? then --tls on)"
                                     : "";
        return lose(closed ? "connection closed by the server" + where + hint
                           : "connection lost" + where + ": " + log_safe(ec.message()));
    }
    counters_.bytes_received += n;
    bytes_this_connection_ += n;
    const auto epoch = epoch_;
    try {
        decoder_.feed(std::span(read_buffer_.data(), n));
        // Weights frames are small; grow only for a stream that fills the buffer (volume).
        if (n == read_buffer_.size() && n < kLargeReadBytes) read_buffer_.resize(kLargeReadBytes);
        while (epoch == epoch_) {
            auto frame = decoder_.next();
            if (!frame) break;
            last_heard_ = Clock::now();
            handle(*frame);
        }
    } catch (const ProtocolError& e) {
        return lose(std::string("protocol error: ") + to_string(e.code()) + ": " + e.what());
    } catch (const std::exception& e) {  // e.g. no memory for a volume: never out of poll()
        return lose(std::string("cannot take the server's data: ") + e.what());
    }
    if (epoch == epoch_) read_more();
}

void ClientConnection::handle(const Frame& frame) {
    if (frame.version != kProtocolVersion && frame.type != MessageType::Error)
        throw ProtocolError(ErrorCode::VersionMismatch,
                            "server speaks protocol version " + std::to_string(frame.version) +
                                ", this client speaks " + std::to_string(kProtocolVersion));
    // Until its HELLO is answered the renderer has not been accepted: nothing else counts yet.
    if (!welcomed_ && frame.type != MessageType::Hello && frame.type != MessageType::Error)
        throw ProtocolError(ErrorCode::ExpectedHello,
                            to_string(frame.type) + " before the server answered HELLO");
    switch (frame.type) {
        case MessageType::Hello:
            return on_welcome(decode_welcome(frame));
        case MessageType::Scene:
            return on_scene(decode_scene(frame));
        case MessageType::Weights:
            return on_weights(decode_weights(frame));
        case MessageType::NotModified:
            decode_not_modified(frame);
            counters_.not_modified++;
            return send(encode_get_weights(generation_));
        case MessageType::Error:
            return on_error(decode_error(frame));
        case MessageType::VolumeChunk:
            return on_volume_chunk(decode_volume_chunk(frame));
        case MessageType::Source:
            return on_source(decode_source(frame));
        case MessageType::Brick:
            return on_brick(decode_brick(frame), frame.payload.size());
        default:
            throw ProtocolError(ErrorCode::UnknownType,
                                "unexpected " + to_string(frame.type) + " from the server");
    }
}

void ClientConnection::on_welcome(const Welcome& welcome) {
    welcomed_ = true;
    connect_timer_.cancel();
    server_name_ = welcome.server;
    state_ = ClientState::Connected;
    counters_.connects++;
    good_timer_.expires_after(options_.backoff_reset_after);
    good_timer_.async_wait(guarded([](ClientConnection& self, const asio::error_code& ec) {
        if (ec) return;
        self.backoff_ = self.options_.backoff_initial;
        self.counters_.good_connects++;
    }));
    fetch_.on_connected();
    if (bricks_) bricks_->on_connected();
}

void ClientConnection::attach_bricks(std::shared_ptr<BrickStore> store) {
    bricks_ = std::make_unique<BrickFetch>(std::move(store));
}

void ClientConnection::bricks_wanted() {
    if (!welcomed_ || !bricks_) return;
    if (auto request = bricks_->next_request()) send(encode(*request));
}

void ClientConnection::on_source(const SourceDescription& source) {
    source_ = source;
    if (!bricks_) return;
    bricks_->on_source(source, server_text());
    bricks_wanted();
}

void ClientConnection::on_brick(const BrickMessage& brick, std::size_t payload_bytes) {
    if (!bricks_) return;  // never asked for: nothing to check it against
    if (const std::string line = bricks_->on_brick(brick, payload_bytes, server_text());
        !line.empty())
        note(line);
    bricks_wanted();
}

void ClientConnection::note(const std::string& line) {
    if (options_.log)
        options_.log(line);
    else
        write_whole_line(stderr, line);
}

void ClientConnection::on_scene(Scene scene) {
    // Refused before anything is built for it; the last good scene stays on screen.
    if (const std::string why = scene_limit_violation(scene, options_.limits); !why.empty())
        return lose(why + "; dropped the connection, keeping the last good scene");
    const SceneChange change =
        scene_ ? compare_scenes(*scene_, scene) : SceneChange{true, true, true};
    if (change.any() || !scene_ || scene_->version != scene.version) {
        if (change.any()) counters_.scene_changes++;
        SceneChange& pending = scene_change_ ? *scene_change_ : scene_change_.emplace();
        pending.volume |= change.volume;
        pending.spec |= change.spec;
        pending.materials |= change.materials;
    }
    scene_ = std::move(scene);
    if (!fetch_.following_scene() || scene_->volume.dims.count() <= 0) return;
    if (!(fetch_.identity() == scene_->volume)) {
        fetch_.forget_request();
        start_fetch();  // another volume now: what we hold is not it
    } else if (fetch_.failed() && !fetch_.requested()) {
        start_fetch();  // once per connection: a restarted trainer may have it right now
    }
    if (fetch_.active() && !fetch_.requested()) request_volume();
}

// Why these weights cannot run with the scene held ("" when they can): a network built for
// another input count would not fit the shader; two for one material leave it unclear which.
std::string ClientConnection::weights_misfit(const WeightsMessage& message) const {
    for (std::size_t i = 0; i < message.sets.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (message.sets[i].material_id == message.sets[j].material_id)
                return "WEIGHTS hold material " + std::to_string(message.sets[i].material_id) +
                       " twice";
    if (!scene_) return {};
    const int inputs = scene_->spec.input_count();
    for (const WeightSet& w : message.sets)
        if (w.inputs != inputs)
            return "WEIGHTS for " + std::to_string(w.inputs) + " inputs (material " +
                   std::to_string(w.material_id) + "), the scene's spec has " +
                   std::to_string(inputs);
    return {};
}

void ClientConnection::on_weights(WeightsMessage message) {
    // The spec's answer to weights that contradict the scene: drop and reconnect.
    if (const std::string why = weights_misfit(message); !why.empty())
        return lose(why + "; dropped the connection, keeping the last good weights");
    weights_ = std::move(message.sets);
    generation_ = message.generation;
    weights_changed_ = true;
    counters_.weight_updates++;
    send(encode_get_weights(generation_));
}

void ClientConnection::on_error(const ErrorMessage& error) {
    counters_.errors++;
    // The peer's words reach a terminal: escaped and cut to a line.
    const std::string text =
        server_text() + ": " + log_safe(error.code, 64) + ": " + log_safe(error.reason, 256);
    if (error.code == to_string(ErrorCode::VolumeUnavailable))
        fetch_.unavailable(text, scene_ && fetch_.identity() == scene_->volume);
    if (error.fatal) return lose(text, /*already_reported=*/true);
    last_error_ = text;
}

void ClientConnection::on_volume_chunk(const VolumeChunk& chunk) {
    const bool was_active = fetch_.active();
    fetch_.accept(chunk);
    if (was_active && fetch_.failed())  // the last chunk's hash check failed: say so
        last_error_ = server_text() + ": volume fetch: " + fetch_.progress().error;
}

void ClientConnection::request_volume() {
    send(encode(fetch_.next_request()));
}

void ClientConnection::send(std::vector<std::uint8_t> frame) {
    outgoing_.push_back(std::move(frame));
    if (!writing_) write_next();
}

void ClientConnection::write_next() {
    if (outgoing_.empty()) return;
    writing_ = true;
    stream_->async_write(
        asio::buffer(outgoing_.front()),
        guarded([](ClientConnection& self, const asio::error_code& ec, std::size_t) {
            self.writing_ = false;
            if (ec) return self.lose("cannot send: " + ec.message());
            self.outgoing_.pop_front();
            self.write_next();
        }));
}

void ClientConnection::update_liveness() {
    if (state_ != ClientState::Connected && state_ != ClientState::Stale) return;
    const auto silent = Clock::now() - last_heard_;
    if (silent > options_.dead_after)
        return lose("nothing heard for " + std::to_string(options_.dead_after.count()) + " ms");
    state_ = silent > options_.stale_after ? ClientState::Stale : ClientState::Connected;
}

void ClientConnection::drop_socket() {
    asio::error_code ignored;
    if (stream_) stream_->tcp().close(ignored);
    resolver_.cancel();
    connect_timer_.cancel();
    good_timer_.cancel();
}

// Gives up this connection and schedules the next attempt; weights and scene stay.
void ClientConnection::lose(const std::string& reason, bool already_reported) {
    last_error_ = already_reported ? reason : server_text() + ": " + reason;
    if (bricks_) bricks_->store().set_connection_error(last_error_);
    counters_.disconnects++;
    drop_socket();
    ++epoch_;  // every handler of this connection is now void
    state_ = ClientState::Reconnecting;
    welcomed_ = false;
    std::uniform_real_distribution<double> spread(0.8, 1.2);  // 256 renderers do not stampede
    const auto delay =
        std::chrono::duration_cast<std::chrono::milliseconds>(backoff_ * spread(jitter_));
    backoff_ = std::min(backoff_ * 2, options_.backoff_max);
    backoff_timer_.expires_after(delay);
    backoff_timer_.async_wait(guarded([](ClientConnection& self, const asio::error_code& ec) {
        if (!ec) self.begin_connect();
    }));
}

}  // namespace volpaint::protocol
