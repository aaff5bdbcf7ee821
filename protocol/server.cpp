#include "protocol/server.h"

#include <list>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include <asio.hpp>
#include <asio/ssl.hpp>

#include "common/base/whole_line.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/volume_hash.h"
#include "protocol/messages.h"
#include "protocol/server_session.h"
#include "protocol/server_state.h"

namespace volpaint::protocol {

void ServerState::log(const std::string& line) const {
    if (options.log)
        options.log(line);
    else
        write_whole_line(stderr, line);  // never mid-line into the trainer's progress
}

std::span<const std::uint8_t> VolumeSnapshot::float_bytes(
    std::uint64_t offset, std::uint64_t n, std::vector<std::uint8_t>& scratch) const {
    if (volume->stored_type() == DataType::Float32)
        return {reinterpret_cast<const std::uint8_t*>(volume->floats().data()) + offset, n};
    // The values covering the bytes asked for (a chunk need not start or end on a value).
    const std::uint64_t first = offset / sizeof(float);
    const std::uint64_t last = (offset + n + sizeof(float) - 1) / sizeof(float);
    scratch.resize((last - first) * sizeof(float));
    volume->values(first, {reinterpret_cast<float*>(scratch.data()), last - first});
    return std::span<const std::uint8_t>(scratch).subspan(offset - first * sizeof(float), n);
}

void ServerState::peer_log(const std::string& address, const std::string& line) {
    if (!peers.log(address, line, std::chrono::steady_clock::now(),
                   [this](const std::string& l) { log(l); }))
        counters.log_lines_suppressed++;
}

class Server::Impl final : private SessionEvents {
  public:
    explicit Impl(ServerOptions options) : acceptor_(io_) {
        state_.options = std::move(options);
        state_.peers = PeerTable(state_.options.peer_limits);
        state_.brick_encoder = BrickEncoder(state_.options.brick_compression);
        state_.bricks_to_corrupt = state_.options.hooks.corrupt_bricks;
        state_.bricks_until_drop = state_.options.hooks.drop_after_bricks;
        if (state_.options.tls) tls_context_ = make_server_tls_context(*state_.options.tls);
        listen();
        accept_next();
        sweep_next();
        thread_ = std::thread([this] { run(); });
    }

    ~Impl() {
        asio::post(io_, [this] {
            asio::error_code ignored;
            acceptor_.close(ignored);
            retry_timer_.cancel();
            sweep_timer_.cancel();
            const auto sessions = sessions_;  // stop() erases from sessions_
            for (const auto& [raw, e] : sessions) e.session->stop();
            io_.stop();
        });
        thread_.join();
    }

    std::uint16_t port() const { return bound_.port; }
    std::string listen_address() const { return bound_.to_string(); }
    bool token_required() const { return !state_.options.token.empty(); }
    std::string tls_fingerprint() const {
        return state_.options.tls ? state_.options.tls->fingerprint : std::string();
    }

    std::uint64_t publish(std::vector<WeightSet> sets) {
        std::set<std::uint32_t> ids;
        for (const auto& s : sets) {
            s.validate();
            if (!ids.insert(s.material_id).second)
                throw std::invalid_argument("publish: material " + std::to_string(s.material_id) +
                                            " appears twice");
        }
        std::lock_guard lock(publish_mutex_);  // orders concurrent publishers; never the network
        const std::uint64_t generation = ++generation_;
        auto frame = std::make_shared<const std::vector<std::uint8_t>>(
            encode(WeightsMessage{generation, std::move(sets)}));
        state_.weights.store(
            std::make_shared<const WeightsSnapshot>(WeightsSnapshot{generation, std::move(frame)}));
        wake_sessions();
        return generation;
    }

    void set_scene(Scene scene) {
        std::lock_guard lock(publish_mutex_);
        auto frame = std::make_shared<const std::vector<std::uint8_t>>(encode(scene));
        state_.scene.store(
            std::make_shared<const SceneSnapshot>(SceneSnapshot{++scene_sequence_, frame}));
        wake_sessions();
    }

    void set_volume(std::shared_ptr<const Volume> volume) {
        std::shared_ptr<const VolumeSnapshot> snapshot;
        if (volume) {
            const std::uint64_t hash = volume_hash(*volume);
            snapshot = std::make_shared<const VolumeSnapshot>(VolumeSnapshot{volume, hash});
            try {
                set_source(std::make_shared<const InMemorySource>(volume), hash);
            } catch (const std::exception& e) {  // the whole fetch still serves it
                state_.log(std::string("protocol server: not serving the volume as bricks: ") +
                           e.what());
                set_source(nullptr, 0);
            }
        } else {
            set_source(nullptr, 0);
        }
        state_.volume.store(snapshot);
    }

    void set_source(std::shared_ptr<const VoxelSource> source, std::uint64_t id) {
        SourceDescription description;
        if (source) description = {id, source->layout(), kBrickEdge};
        auto frame = std::make_shared<const std::vector<std::uint8_t>>(encode(description));
        std::lock_guard lock(publish_mutex_);
        state_.source.store(std::make_shared<const SourceSnapshot>(
            SourceSnapshot{++source_sequence_, std::move(description), std::move(source), frame}));
        wake_sessions();
    }

    std::uint64_t generation() const {
        auto w = state_.weights.load();
        return w ? w->generation : 0;
    }

    ServerStats stats() const {
        const auto& c = state_.counters;
        return {
            c.accepted.load(),          c.handshakes.load(),           c.clients.load(),
            c.refused.load(),           c.write_timeouts.load(),       c.weights_sent.load(),
            c.volume_bytes_sent.load(), c.handshaking.load(),          c.handshakes_evicted.load(),
            c.token_failures.load(),    c.log_lines_suppressed.load(), c.tls_failures.load(),
            c.bricks_sent.load(),       c.brick_bytes_sent.load()};
    }

  private:
    // A handler that throws is a bug, but it must not take the trainer down with it.
    void run() {
        for (;;) {
            try {
                io_.run();
                return;
            } catch (const std::exception& e) {
                state_.log(std::string("protocol server: internal error (continuing): ") +
                           e.what());
            }
        }
    }

    void listen() {
        const HostPort& want = state_.options.listen;
        try {
            const auto address = asio::ip::make_address(want.host);
            const asio::ip::tcp::endpoint endpoint(address, want.port);
            acceptor_.open(endpoint.protocol());
            acceptor_.set_option(asio::ip::tcp::acceptor::reuse_address(true));
            acceptor_.bind(endpoint);
            acceptor_.listen(asio::socket_base::max_listen_connections);
            bound_ = {want.host, acceptor_.local_endpoint().port()};
        } catch (const std::exception& e) {
            throw std::runtime_error("protocol server: cannot listen on " + want.to_string() +
                                     ": " + e.what());
        }
        const bool exposed = !acceptor_.local_endpoint().address().is_loopback();
        if (exposed && !token_required())
            state_.log("protocol server: warning: reachable from other machines without a token");
        if (exposed && !tls_context_)
            state_.log(
                "protocol server: warning: reachable from other machines without TLS: the "
                "token, weights and volume cross the network in clear");
        state_.log("protocol server: listening on " + bound_.to_string() +
                   (token_required() ? ", token required"
                                     : ", no token required (anyone who reaches it may connect)"));
        if (tls_context_)
            state_.log("protocol server: TLS on; certificate fingerprint " + tls_fingerprint() +
                       " (" + state_.options.tls->certificate_file.string() +
                       "); renderers pin it with --tls-fingerprint");
    }

    void accept_next() {
        acceptor_.async_accept([this](const asio::error_code& ec, asio::ip::tcp::socket socket) {
            if (ec == asio::error::operation_aborted) return;
            if (ec) {  // e.g. out of file descriptors: wait rather than spin
                state_.log("protocol server: accept failed: " + ec.message());
                retry_timer_.expires_after(std::chrono::milliseconds(100));
                retry_timer_.async_wait([this](const asio::error_code& e) {
                    if (!e) accept_next();
                });
                return;
            }
            start_session(std::move(socket));
            accept_next();
        });
    }

    void start_session(asio::ip::tcp::socket socket) {
        state_.counters.accepted++;
        state_.counters.clients++;
        auto stream = tls_context_ ? ByteStream(std::move(socket), *tls_context_)
                                   : ByteStream(std::move(socket));
        auto session = std::make_shared<ServerSession>(std::move(stream), state_, events());
        sessions_.emplace(session.get(), Entry{session, false, false, {}});
        // No room past HELLO either way: say so now rather than after a handshake.
        if (authenticated_ >= state_.options.max_clients) return refuse_full(*session);
        make_handshake_room(session->address());
        enter_handshake(*session);
        session->start();
    }

    SessionEvents& events() { return *this; }  // the base is private: only sessions see it

    void refuse_full(ServerSession& session) {
        session.refuse(
            ErrorCode::ServerFull,
            "server already serves " + std::to_string(state_.options.max_clients) + " clients");
    }

    // Drops the oldest handshaking connection of this address, else of all, while either
    // budget is full, so that a flood of silent connections only ever displaces itself.
    void make_handshake_room(const std::string& address) {
        const std::size_t per_address =
            std::max<std::size_t>(1, state_.options.max_handshakes_per_address);
        const std::size_t total = std::max<std::size_t>(1, state_.options.max_handshakes);
        const auto count = handshakes_per_address_.find(address);
        if (count != handshakes_per_address_.end() && count->second >= per_address)
            evict(oldest_handshake(&address));  // one in, one out: the count was <= the budget
        if (handshaking_.size() >= total) evict(oldest_handshake(nullptr));
    }

    ServerSession* oldest_handshake(const std::string* address) const {
        for (ServerSession* s : handshaking_)
            if (!address || s->address() == *address) return s;
        return nullptr;  // unreachable while the counts agree with the queue
    }

    void evict(ServerSession* oldest) {
        if (!oldest) return;  // only if the counts disagreed with the queue: a bug, not a loop
        leave_handshake(*oldest);
        state_.counters.handshakes_evicted++;
        oldest->refuse(ErrorCode::HandshakeTimeout,
                       "dropped for a newer connection: the server's budget for connections "
                       "that have not sent HELLO is full and this one waited longest");
    }

    void enter_handshake(ServerSession& session) {
        Entry& e = sessions_.at(&session);
        e.handshaking = true;
        e.queue_pos = handshaking_.insert(handshaking_.end(), &session);
        handshakes_per_address_[session.address()]++;
        state_.counters.handshaking++;
    }

    void leave_handshake(ServerSession& session) {
        const auto it = sessions_.find(&session);
        if (it == sessions_.end() || !it->second.handshaking) return;
        it->second.handshaking = false;
        handshaking_.erase(it->second.queue_pos);
        const auto count = handshakes_per_address_.find(session.address());
        if (--count->second == 0) handshakes_per_address_.erase(count);
        state_.counters.handshaking--;
    }

    // SessionEvents
    bool admit(ServerSession& session) override {
        leave_handshake(session);
        if (authenticated_ >= state_.options.max_clients) return false;
        sessions_.at(&session).authenticated = true;
        authenticated_++;
        return true;
    }
    void left_handshake(ServerSession& session) override { leave_handshake(session); }
    void closed(ServerSession& session) override {
        leave_handshake(session);
        const auto it = sessions_.find(&session);
        if (it == sessions_.end()) return;
        if (it->second.authenticated) authenticated_--;
        state_.counters.clients--;
        sessions_.erase(it);  // may destroy the session: nothing after this touches it
    }

    // Once a second: suppressed-line summaries, forgetting old token failures.
    void sweep_next() {
        sweep_timer_.expires_after(std::chrono::seconds(1));
        sweep_timer_.async_wait([this](const asio::error_code& ec) {
            if (ec) return;
            state_.peers.sweep(std::chrono::steady_clock::now(),
                               [this](const std::string& l) { state_.log(l); });
            sweep_next();
        });
    }

    // Coalesced: a burst of publishes wakes the server thread once.
    void wake_sessions() {
        if (wake_pending_.exchange(true)) return;
        asio::post(io_, [this] {
            wake_pending_ = false;
            for (const auto& [raw, e] : sessions_) e.session->pump();
        });
    }

    // Before io_: sessions in handlers io_ still holds when it is destroyed refer to it.
    std::unique_ptr<asio::ssl::context> tls_context_;  // set: every session speaks TLS
    asio::io_context io_{1};                           // one thread runs it (others only post)
    asio::ip::tcp::acceptor acceptor_;
    asio::steady_timer retry_timer_{io_};
    asio::steady_timer sweep_timer_{io_};
    ServerState state_;
    HostPort bound_;

    // Server thread only. Every open session, and which budget it counts against.
    struct Entry {
        std::shared_ptr<ServerSession> session;
        bool handshaking = false, authenticated = false;
        std::list<ServerSession*>::iterator queue_pos;
    };
    std::unordered_map<ServerSession*, Entry> sessions_;
    std::list<ServerSession*> handshaking_;  // oldest first
    std::unordered_map<std::string, std::size_t> handshakes_per_address_;
    std::size_t authenticated_ = 0;
    std::mutex publish_mutex_;
    std::uint64_t generation_ = 0, scene_sequence_ = 0, source_sequence_ = 0;
    std::atomic<bool> wake_pending_{false};
    std::thread thread_;
};

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Server::~Server() = default;
std::uint16_t Server::port() const {
    return impl_->port();
}
std::string Server::listen_address() const {
    return impl_->listen_address();
}
bool Server::token_required() const {
    return impl_->token_required();
}
std::string Server::tls_fingerprint() const {
    return impl_->tls_fingerprint();
}
std::uint64_t Server::publish(std::vector<WeightSet> sets) {
    return impl_->publish(std::move(sets));
}
void Server::set_scene(Scene scene) {
    impl_->set_scene(std::move(scene));
}
void Server::set_volume(std::shared_ptr<const Volume> volume) {
    impl_->set_volume(std::move(volume));
}
void Server::set_source(std::shared_ptr<const VoxelSource> source, std::uint64_t id) {
    impl_->set_source(std::move(source), id);
}
std::uint64_t Server::generation() const {
    return impl_->generation();
}
ServerStats Server::stats() const {
    return impl_->stats();
}

}  // namespace volpaint::protocol
