#pragma once
// What a client reports of its connection (state and counters), shared by the public Client and
// the connection that keeps them.
#include <cstdint>
#include <string>

namespace volpaint::protocol {

enum class ClientState {
    Connecting,    // first connection not yet accepted
    Connected,     // accepted and hearing from the server
    Stale,         // connected, but nothing heard for stale_after (trainer stalled?)
    Reconnecting,  // lost or refused: waiting out the back-off, then trying again
};
std::string to_string(ClientState state);  // defined in client.cpp

struct ClientCounters {
    std::uint64_t connects = 0;        // accepted by a server (HELLO answered)
    std::uint64_t disconnects = 0;     // connections lost, refused or failed
    std::uint64_t good_connects = 0;   // stayed up backoff_reset_after: the back-off was reset
    std::uint64_t scene_changes = 0;   // SCENE frames that changed something
    std::uint64_t weight_updates = 0;  // WEIGHTS frames
    std::uint64_t not_modified = 0;
    std::uint64_t errors = 0;  // ERROR frames received
    std::uint64_t bytes_received = 0;
};

}  // namespace volpaint::protocol
