#pragma once
// How the trainer's server listens and what it allows: its own header, so that the sessions and
// their shared state need not include the public Server.
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "protocol/endpoint.h"
#include "protocol/peer_table.h"
#include "protocol/tls.h"

namespace volpaint::protocol {

// Faults the tests inject into a real server, since TCP and the frame CRC hide real ones.
struct ServerTestHooks {
    int corrupt_bricks = 0;     // flip one voxel byte of the next N bricks after hashing them
    int drop_after_bricks = 0;  // end the first connection that is sent this many bricks
};

struct ServerOptions {
    HostPort listen{"127.0.0.1", kDefaultPort};  // port 0: any free port (see Server::port())
    std::string token;                           // empty: no token required
    // Set: every connection speaks TLS with this identity (protocol/tls.h) before any frame.
    std::optional<TlsIdentity> tls;
    std::string name = "volpaint-trainer";
    std::chrono::milliseconds handshake_timeout{5000};  // connect to HELLO
    std::chrono::milliseconds idle_timeout{30000};      // silence from a client after HELLO
    std::chrono::milliseconds write_timeout{5000};      // one frame not taken by the peer
    std::chrono::milliseconds keepalive{1000};  // a held GET_WEIGHTS is answered NOT_MODIFIED
    std::chrono::milliseconds linger{500};      // after a fatal ERROR: time for the peer to read it
    // Two budgets, so that connections which never finish HELLO cannot lock out renderers that
    // do: max_clients counts connections past HELLO; max_handshakes (all addresses) and
    // max_handshakes_per_address count those still before it. A new connection over a handshake
    // budget drops the oldest handshaking one (of its address, else of all) to make room.
    std::size_t max_clients = 4096;
    std::size_t max_handshakes = 256;
    std::size_t max_handshakes_per_address = 64;
    PeerLimits peer_limits;  // per address: back-off after wrong tokens, log lines
    std::size_t volume_chunk_bytes = 1u << 20;  // capped at kMaxChunkBytes
    // libdeflate level for BRICK data (1 fastest .. 12; 0: never), kept only where it saves an
    // eighth, for peers on other hosts: on loopback bytes cost less than deflating them (see
    // protocol/README.md, "Bricks", for what it costs and saves).
    int brick_compression = 1;
    bool compress_bricks_on_loopback = false;
    ServerTestHooks hooks;
    // One line per event worth a log (start-up, refusals, drops); default: std::clog.
    std::function<void(const std::string&)> log;
};

}  // namespace volpaint::protocol
