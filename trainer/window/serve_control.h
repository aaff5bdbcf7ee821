#pragma once
// Serving to renderers from the window, switched on and off while it runs (the panel's "Serve to
// renderers"; --serve starts with it on): the settings come from the command line once, the
// server (trainer/engine/weight_server.h) is made at each start and dropped at each stop, which
// closes its port. While it serves it says where, and what to type on the render PC.
#include <memory>
#include <optional>
#include <string>

#include "protocol/endpoint.h"
#include "protocol/tls_options.h"
#include "protocol/token_source.h"

namespace volpaint {

class Engine;
class WeightServer;

// --listen, the token flags and the TLS flags as given; resolved at each start, so a token file
// or a TLS identity is read (or made) only when serving begins.
struct ServeSettings {
    protocol::HostPort listen;
    protocol::TokenFlags token;
    protocol::TlsFlags tls;
};
// What the panel shows while serving.
struct ServeInfo {
    std::string address;           // where it listens, "0.0.0.0:47800"
    std::string renderer_command;  // to paste on the render PC
    std::string tls_fingerprint;   // "" over plain TCP
    std::string token;             // the token, or where it is kept; "" when none is required
    std::string status;            // renderers connected, frames sent
};

class ServeControl {
  public:
    explicit ServeControl(ServeSettings settings);
    ~ServeControl();
    ServeControl(ServeControl&&) noexcept;
    ServeControl& operator=(ServeControl&&) noexcept;

    // Listens and publishes the engine's scene and weights. Throws std::exception with the
    // reason (the address in use, an unreadable token file); it stays off then.
    void start(const Engine& engine);
    void stop();  // closes every connection and the port
    bool serving() const { return server_ != nullptr; }
    // Why the last start failed; "" once one succeeds.
    const std::string& refusal() const { return refusal_; }

    // Both do nothing while off.
    void publish(const Engine& engine);
    void update_scene(const Engine& engine);

    ServeInfo info() const;  // only while serving

  private:
    void listen(const Engine& engine);

    ServeSettings settings_;
    std::string token_;  // as resolved at the last start
    std::string refusal_;
    std::unique_ptr<WeightServer> server_;
};

// What a token is called on the panel and how a renderer presents it.
struct TokenHint {
    std::string file;   // the trainer read it from this file: the renderer may use the same one
    std::string token;  // otherwise the token itself ("" none)
};

// "volpaint-renderer --connect HOST:PORT" with the flags this server needs: the token, and the
// TLS flags where the renderer's --tls auto would not decide as the server did, plus the
// fingerprint to pin. `connect` is where the render PC reaches the trainer.
std::string renderer_command_line(const protocol::HostPort& connect, const TokenHint& token,
                                  const std::string& tls_fingerprint);

// The address a render PC uses for a server bound to `listen`: this machine's host name for an
// any-address bind (0.0.0.0, ::), else the address itself.
protocol::HostPort reachable_address(const protocol::HostPort& listen, std::uint16_t bound_port);

}  // namespace volpaint
