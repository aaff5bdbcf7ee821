#include "protocol/client.h"

#include <deque>
#include <random>

#include <asio.hpp>

#include "common/volume_hash.h"
#include "protocol/frame_decoder.h"
#include "protocol/messages.h"

namespace volpaint::protocol {

std::string to_string(ClientState state) {
    switch (state) {
        case ClientState::Connecting:
            return "connecting";
        case ClientState::Connected:
            return "connected";
        case ClientState::Stale:
            return "stale";
        case ClientState::Reconnecting:
            return "reconnecting";
    }
    return "unknown";
}

using Clock = std::chrono::steady_clock;

class Client::Impl : public std::enable_shared_from_this<Impl> {
  public:
    Impl(asio::io_context& io, ClientOptions options)
        : io_(io),
          options_(std::move(options)),
          socket_(io),
          resolver_(io),
          connect_timer_(io),
          backoff_timer_(io),
          backoff_(options_.backoff_initial),
          jitter_(std::random_device{}()) {}

    ~Impl() { drop_socket(); }

    void start() { begin_connect(); }

    void poll() {
        if (io_.stopped()) io_.restart();  // poll() stops an io_context that ran out of work
        const auto until = Clock::now() + options_.poll_budget;
        while (io_.poll_one() > 0 && Clock::now() < until) {
        }
        update_liveness();
    }

    ClientState state_ = ClientState::Connecting;
    std::string last_error_, server_name_;
    ClientCounters counters_;
    std::vector<WeightSet> weights_;
    std::uint64_t generation_ = 0;
    bool weights_changed_ = false;
    std::optional<Scene> scene_;
    std::optional<SceneChange> scene_change_;
    VolumeFetch fetch_;

    void fetch_volume() {
        if (!scene_ || scene_->volume.dims.count() <= 0) return;
        const bool held =
            fetch_.progress().state == FetchState::Done && fetch_.identity() == scene_->volume;
        want_volume_ = true;  // from now on, follow the scene's volume
        if (held || (fetch_.active() && fetch_.identity() == scene_->volume)) return;
        fetch_.start(scene_->volume);
        if (welcomed_) request_volume();
    }

  private:
    // Handlers hold a weak pointer and the connection's epoch: after the Client is gone, or once
    // its connection was replaced, they do nothing.
    template <typename F>
    auto guarded(F f) {
        return [weak = weak_from_this(), epoch = epoch_, f](auto&&... args) {
            auto self = weak.lock();
            if (!self || self->epoch_ != epoch) return;
            f(*self, std::forward<decltype(args)>(args)...);
        };
    }

    std::string server_text() const { return "server " + options_.server.to_string(); }

    void begin_connect() {
        ++epoch_;
        welcomed_ = false;
        decoder_ = FrameDecoder(kMaxPayloadBytes);
        outgoing_.clear();
        writing_ = false;
        socket_ = asio::ip::tcp::socket(io_);
        connect_timer_.expires_after(options_.connect_timeout);
        connect_timer_.async_wait(guarded([](Impl& self, const asio::error_code& ec) {
            if (!ec && !self.welcomed_)
                self.lose("connection not accepted within " +
                          std::to_string(self.options_.connect_timeout.count()) + " ms");
        }));
        asio::error_code ec;
        const auto address = asio::ip::make_address(options_.server.host, ec);
        if (!ec) return connect_to({asio::ip::tcp::endpoint(address, options_.server.port)});
        // A host name: resolved off the render thread by Asio's resolver.
        resolver_.async_resolve(options_.server.host, std::to_string(options_.server.port),
                                guarded([](Impl& self, const asio::error_code& e,
                                           const asio::ip::tcp::resolver::results_type& results) {
                                    if (e) return self.lose("cannot resolve host: " + e.message());
                                    self.connect_to({results.begin(), results.end()});
                                }));
    }

    void connect_to(std::vector<asio::ip::tcp::endpoint> endpoints) {
        asio::async_connect(
            socket_, endpoints,
            guarded([](Impl& self, const asio::error_code& ec, const asio::ip::tcp::endpoint&) {
                if (ec) return self.lose("cannot connect: " + ec.message());
                self.on_connected();
            }));
    }

    void on_connected() {
        asio::error_code ignored;
        socket_.set_option(asio::ip::tcp::no_delay(true), ignored);
        last_heard_ = Clock::now();
        send(encode(Hello{options_.name, options_.token}));
        // A new connection holds nothing: the server restarted, or its generations differ.
        send(encode_get_weights(0));
        read_more();
    }

    void read_more() {
        socket_.async_read_some(asio::buffer(read_buffer_),
                                guarded([](Impl& self, const asio::error_code& ec, std::size_t n) {
                                    self.on_read(ec, n);
                                }));
    }

    void on_read(const asio::error_code& ec, std::size_t n) {
        if (ec) {
            const std::string where = decoder_.mid_frame() ? " in the middle of a frame" : "";
            return lose(ec == asio::error::eof ? "connection closed by the server" + where
                                               : "connection lost" + where + ": " + ec.message());
        }
        counters_.bytes_received += n;
        const auto epoch = epoch_;
        try {
            decoder_.feed(std::span(read_buffer_.data(), n));
            // Weights frames are small; grow only for a stream that fills the buffer (volume).
            if (n == read_buffer_.size() && n < kLargeReadBytes)
                read_buffer_.resize(kLargeReadBytes);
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

    void handle(const Frame& frame) {
        if (frame.version != kProtocolVersion && frame.type != MessageType::Error)
            throw ProtocolError(ErrorCode::VersionMismatch,
                                "server speaks protocol version " + std::to_string(frame.version) +
                                    ", this client speaks " + std::to_string(kProtocolVersion));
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
                return fetch_.accept(decode_volume_chunk(frame));
            default:
                throw ProtocolError(ErrorCode::UnknownType,
                                    "unexpected " + to_string(frame.type) + " from the server");
        }
    }

    void on_welcome(const Welcome& w) {
        welcomed_ = true;
        connect_timer_.cancel();
        server_name_ = w.server;
        state_ = ClientState::Connected;
        backoff_ = options_.backoff_initial;
        counters_.connects++;
        volume_requested_ = false;
    }

    void on_scene(Scene scene) {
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
        if (!want_volume_ || scene_->volume.dims.count() <= 0) return;
        if (!(fetch_.identity() == scene_->volume)) {
            fetch_.start(scene_->volume);  // another volume now: what we hold is not it
            volume_requested_ = false;
        }
        if (fetch_.active() && !volume_requested_) request_volume();
    }

    void on_weights(WeightsMessage m) {
        weights_ = std::move(m.sets);
        generation_ = m.generation;
        weights_changed_ = true;
        counters_.weight_updates++;
        send(encode_get_weights(generation_));
    }

    void on_error(const ErrorMessage& e) {
        counters_.errors++;
        const std::string text = server_text() + ": " + e.code + ": " + e.reason;
        if (e.code == to_string(ErrorCode::VolumeUnavailable)) {
            // Only a failure when the server's own scene names the volume we ask for; else
            // a SCENE naming another volume is on its way and restarts the fetch.
            if (fetch_.active() && scene_ && fetch_.identity() == scene_->volume) fetch_.fail(text);
        }
        if (e.fatal) return lose(text, /*already_reported=*/true);
        last_error_ = text;
    }

    void request_volume() {
        volume_requested_ = true;
        send(encode(fetch_.next_request()));
    }

    void send(std::vector<std::uint8_t> frame) {
        outgoing_.push_back(std::move(frame));
        if (!writing_) write_next();
    }

    void write_next() {
        if (outgoing_.empty()) return;
        writing_ = true;
        asio::async_write(socket_, asio::buffer(outgoing_.front()),
                          guarded([](Impl& self, const asio::error_code& ec, std::size_t) {
                              self.writing_ = false;
                              if (ec) return self.lose("cannot send: " + ec.message());
                              self.outgoing_.pop_front();
                              self.write_next();
                          }));
    }

    void update_liveness() {
        if (state_ != ClientState::Connected && state_ != ClientState::Stale) return;
        const auto silent = Clock::now() - last_heard_;
        if (silent > options_.dead_after)
            return lose("nothing heard for " + std::to_string(options_.dead_after.count()) + " ms");
        state_ = silent > options_.stale_after ? ClientState::Stale : ClientState::Connected;
    }

    void drop_socket() {
        asio::error_code ignored;
        socket_.close(ignored);
        resolver_.cancel();
        connect_timer_.cancel();
    }

    // Gives up this connection and schedules the next attempt; weights and scene stay.
    void lose(const std::string& reason, bool already_reported = false) {
        last_error_ = already_reported ? reason : server_text() + ": " + reason;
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
        backoff_timer_.async_wait(guarded([](Impl& self, const asio::error_code& ec) {
            if (!ec) self.begin_connect();
        }));
    }

    asio::io_context& io_;
    ClientOptions options_;
    asio::ip::tcp::socket socket_;
    asio::ip::tcp::resolver resolver_;
    asio::steady_timer connect_timer_, backoff_timer_;
    std::chrono::milliseconds backoff_;
    std::mt19937 jitter_;
    std::uint64_t epoch_ = 0;
    bool welcomed_ = false;
    bool want_volume_ = false;
    bool volume_requested_ = false;
    FrameDecoder decoder_{kMaxPayloadBytes};
    static constexpr std::size_t kLargeReadBytes = 256u << 10;
    std::vector<std::uint8_t> read_buffer_ = std::vector<std::uint8_t>(4096);
    std::deque<std::vector<std::uint8_t>> outgoing_;  // HELLO, GET_WEIGHTS, VOLUME_REQUEST only
    bool writing_ = false;
    Clock::time_point last_heard_ = Clock::now();
};

Client::Client(ClientOptions options) : owned_io_(std::make_unique<asio::io_context>(1)) {
    impl_ = std::make_shared<Impl>(*owned_io_, std::move(options));
    impl_->start();
}

Client::Client(asio::io_context& io, ClientOptions options)
    : impl_(std::make_shared<Impl>(io, std::move(options))) {
    impl_->start();
}

Client::~Client() {
    impl_.reset();
}

void Client::poll() {
    impl_->poll();
}
ClientState Client::state() const {
    return impl_->state_;
}
const std::string& Client::last_error() const {
    return impl_->last_error_;
}
const std::string& Client::server_name() const {
    return impl_->server_name_;
}
const ClientCounters& Client::counters() const {
    return impl_->counters_;
}
const std::vector<WeightSet>& Client::weights() const {
    return impl_->weights_;
}
const WeightSet* Client::weights_for(std::uint32_t material_id) const {
    for (const auto& w : impl_->weights_)
        if (w.material_id == material_id) return &w;
    return nullptr;
}
std::uint64_t Client::weights_generation() const {
    return impl_->generation_;
}
bool Client::take_weights_changed() {
    return std::exchange(impl_->weights_changed_, false);
}
const std::optional<Scene>& Client::scene() const {
    return impl_->scene_;
}
std::optional<SceneChange> Client::take_scene_change() {
    return std::exchange(impl_->scene_change_, std::nullopt);
}
void Client::fetch_volume() {
    impl_->fetch_volume();
}
const FetchProgress& Client::volume_progress() const {
    return impl_->fetch_.progress();
}
std::shared_ptr<const Volume> Client::fetched_volume() const {
    return impl_->fetch_.volume();
}

}  // namespace volpaint::protocol
