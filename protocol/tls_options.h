#pragma once
// The TLS flags of the trainer, the renderer and the probe, declared and resolved in one place.
//   --tls on|off|auto    auto (the default): TLS unless the address is loopback, where it would
//                        protect nothing; both ends decide the same way from the same address.
//   trainer:             --tls-dir DIR (its identity; default <user config>/tls)
//   renderer, probe:     --tls-fingerprint FP (pin), else --tls-known-trainers FILE (trust on
//                        first use; default <user config>/known_trainers)
#include <optional>
#include <string>

#include "common/base/cli.h"
#include "protocol/endpoint.h"
#include "protocol/tls.h"
#include "protocol/trainer_trust.h"

namespace volpaint::protocol {

// 127.0.0.0/8, ::1 and "localhost": the connection never leaves this machine.
bool is_loopback_host(const std::string& host);

// What the TLS flags said; empty: not given.
struct TlsFlags {
    std::string mode = "auto";   // on, off or auto
    std::string dir;             // trainer: --tls-dir
    std::string fingerprint;     // renderer, probe: --tls-fingerprint
    std::string known_trainers;  // renderer, probe: --tls-known-trainers
};

// Declares --tls and --tls-dir bound to `flags`.
void declare_server_tls_options(cli::Program& cli, TlsFlags& flags);
// The identity to serve with (made on first start), or nothing for plain TCP. Throws naming the
// flag or the identity's file.
std::optional<TlsIdentity> resolve_server_tls(const TlsFlags& flags, const HostPort& listen);

// Declares --tls, --tls-fingerprint and --tls-known-trainers bound to `flags`.
void declare_client_tls_options(cli::Program& cli, TlsFlags& flags);
// Throws std::invalid_argument naming the flag for a malformed fingerprint or a pin with TLS off.
ClientTls resolve_client_tls(const TlsFlags& flags, const HostPort& server);

}  // namespace volpaint::protocol
