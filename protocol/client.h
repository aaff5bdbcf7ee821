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
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/learning/weight_set.h"
#include "protocol/client_options.h"
#include "protocol/client_status.h"
#include "protocol/scene.h"
#include "protocol/volume_fetch.h"

namespace asio {
class io_context;
}

namespace volpaint::protocol {

class ClientConnection;
struct SourceDescription;  // protocol/source_description.h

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

    // What the server serves brick by brick (its newest SOURCE), or null; a RemoteSource
    // (protocol/remote_source.h) fetches those bricks on a connection of its own.
    const SourceDescription* source() const;

  private:
    std::unique_ptr<asio::io_context> owned_io_;    // declared first: outlives connection_
    std::shared_ptr<ClientConnection> connection_;  // protocol/client_connection.h
};

}  // namespace volpaint::protocol
