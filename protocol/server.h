#pragma once
// The trainer's side of the wire: one thread of its own serves any number of renderers.
// publish(), set_scene() and set_volume() swap an immutable snapshot and wake the server thread;
// they never wait for the network. Each client long-polls (GET_WEIGHTS with the generation it
// holds), so a client is sent the newest generation when it next asks: nothing queues behind a
// slow client, and it cannot delay anyone else.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/learning/weight_set.h"
#include "common/volume/volume.h"
#include "common/volume/voxel_source.h"
#include "protocol/scene.h"
#include "protocol/server_options.h"

namespace volpaint::protocol {

struct ServerStats {
    std::uint64_t accepted = 0;        // TCP connections
    std::uint64_t handshakes = 0;      // HELLOs accepted
    std::uint64_t clients = 0;         // connections open now
    std::uint64_t refused = 0;         // closed after a fatal ERROR (bad peer, timeout, full)
    std::uint64_t write_timeouts = 0;  // dropped because they stopped reading
    std::uint64_t weights_sent = 0;    // WEIGHTS frames
    std::uint64_t volume_bytes_sent = 0;
    std::uint64_t handshaking = 0;           // connections open now and not past HELLO
    std::uint64_t handshakes_evicted = 0;    // dropped to make room in a handshake budget
    std::uint64_t token_failures = 0;        // HELLOs with a missing or wrong token
    std::uint64_t log_lines_suppressed = 0;  // over a peer address's log rate
    std::uint64_t tls_failures = 0;          // TLS handshakes that failed (e.g. a plain peer)
    std::uint64_t bricks_sent = 0;           // BRICK frames
    std::uint64_t brick_bytes_sent = 0;      // their payloads, as sent (compressed or not)
};

class Server {
  public:
    // Binds and starts serving; logs where it listens and whether a token is required.
    // Throws std::runtime_error naming the address when it cannot listen.
    explicit Server(ServerOptions options);
    ~Server();  // closes every connection and joins the server thread
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    std::uint16_t port() const;          // the bound port (useful with port 0)
    std::string listen_address() const;  // "127.0.0.1:47800"
    bool token_required() const;
    std::string tls_fingerprint() const;  // the certificate's; "" over plain TCP

    // Thread-safe, non-blocking. Each call is one generation (1, 2, ...) carrying every
    // material's newest WeightSet. Throws std::invalid_argument for a set the wire cannot carry
    // (shape mismatch, NaN, duplicate material id); nothing is published then.
    std::uint64_t publish(std::vector<WeightSet> sets);
    void set_scene(Scene scene);  // sent to every client now and to each one on HELLO
    // Served to VOLUME_REQUESTs naming its hash (computed here: O(voxels)); nullptr: none.
    // Also serves it brick by brick (InMemorySource: one level; id: that hash) until set_source.
    void set_volume(std::shared_ptr<const Volume> volume);
    // Served to BRICK_REQUESTs, described to every client in SOURCE (now, and after each HELLO).
    // `id` names its voxels: a renderer holding bricks of this id keeps them across reconnects,
    // so another content must get another id. nullptr: none. Reads run on the server thread.
    void set_source(std::shared_ptr<const VoxelSource> source, std::uint64_t id);

    std::uint64_t generation() const;  // of the newest publish, 0 before the first
    ServerStats stats() const;

  private:
    class Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace volpaint::protocol
