#pragma once
// The renderer's side of the wire, driven from its frame loop: call poll() once per frame (it
// never blocks: the io_context is only ever poll()ed), then read the newest state.
//
//   client.poll();
//   if (auto change = client.take_scene_change()) { if (change->spec) rebuild_shader(); ... }
//   if (client.take_weights_changed()) upload(client.weights());
//   draw_status(to_string(client.state()));
//
// It keeps the last good weights and scene while the trainer is away, reconnects with
// exponential back-off, and resumes a volume fetch where it stopped.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/learning/weight_set.h"
#include "protocol/endpoint.h"
#include "protocol/scene.h"
#include "protocol/trainer_trust.h"
#include "protocol/volume_fetch.h"

namespace asio {
class io_context;
}

namespace volpaint::protocol {

class ClientConnection;

enum class ClientState {
    Connecting,    // first connection not yet accepted
    Connected,     // accepted and hearing from the server
    Stale,         // connected, but nothing heard for stale_after (trainer stalled?)
    Reconnecting,  // lost or refused: waiting out the back-off, then trying again
};
std::string to_string(ClientState state);

struct ClientOptions {
    HostPort server{"127.0.0.1", kDefaultPort};
    std::string token;
    // Enabled: TLS first, and the trainer's certificate judged (protocol/trainer_trust.h)
    // before HELLO carries the token.
    ClientTls tls;
    std::string name = "volpaint-renderer";
    std::chrono::milliseconds connect_timeout{3000};
    std::chrono::milliseconds stale_after{3000};  // the server speaks at least every keepalive
    std::chrono::milliseconds dead_after{10000};  // then drop the connection and reconnect
    std::chrono::milliseconds backoff_initial{100};
    std::chrono::milliseconds backoff_max{2000};
    std::chrono::microseconds poll_budget{2000};  // most time one poll() spends on handlers
    // What this renderer can take: a SCENE over them is refused on arrival (the connection is
    // dropped, the last good scene kept), a volume over max_volume_bytes is never allocated.
    SceneLimits limits;
    // Notes worth a line that are not errors (a trainer trusted on first use); default std::clog.
    std::function<void(const std::string&)> log;
};

struct ClientCounters {
    std::uint64_t connects = 0;        // accepted by a server (HELLO answered)
    std::uint64_t disconnects = 0;     // connections lost, refused or failed
    std::uint64_t scene_changes = 0;   // SCENE frames that changed something
    std::uint64_t weight_updates = 0;  // WEIGHTS frames
    std::uint64_t not_modified = 0;
    std::uint64_t errors = 0;  // ERROR frames received
    std::uint64_t bytes_received = 0;
};

class Client {
  public:
    explicit Client(ClientOptions options);  // owns its io_context; starts connecting
    // Shares an io_context with other clients (tools and benchmarks with thousands of them).
    Client(asio::io_context& io, ClientOptions options);
    ~Client();
    Client(const Client&) = delete;
    Client& operator=(const Client&) = delete;

    void poll();  // runs ready handlers for at most poll_budget, then updates state()

    ClientState state() const;
    const std::string& last_error() const;  // names the server and the reason; "" if none
    const std::string& server_name() const;
    const ClientCounters& counters() const;

    // The newest weights received, kept across disconnects; empty before the first.
    const std::vector<WeightSet>& weights() const;
    const WeightSet* weights_for(std::uint32_t material_id) const;
    std::uint64_t weights_generation() const;  // the server's generation; 0 before the first
    bool take_weights_changed();               // true once per WEIGHTS frame since last asked

    const std::optional<Scene>& scene() const;
    // What changed since last asked (the first scene reports everything), or nothing.
    std::optional<SceneChange> take_scene_change();

    // Fetches scene()->volume from the server (no-op without a scene or when it is already
    // held). Resumes by itself after a reconnect; from then on it follows the scene: a SCENE
    // naming another volume starts fetching that one.
    void fetch_volume();
    const FetchProgress& volume_progress() const;
    std::shared_ptr<const Volume> fetched_volume() const;  // once Done and hash-checked

  private:
    std::unique_ptr<asio::io_context> owned_io_;    // declared first: outlives connection_
    std::shared_ptr<ClientConnection> connection_;  // protocol/client_connection.h
};

}  // namespace volpaint::protocol
