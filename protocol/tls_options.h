#pragma once
// The TLS flags of the trainer, the renderer and the probe, declared and resolved in one place.
//   --tls on|off|auto    auto (the default): TLS unless the address is loopback, where it would
//                        protect nothing; both ends decide the same way from the same address.
//   trainer:             --tls-dir DIR (its identity; default <user config>/tls)
//   renderer, probe:     --tls-fingerprint FP (pin), else --tls-known-trainers FILE (trust on
//                        first use; default <user config>/known_trainers)
#include <optional>
#include <string>

#include "common/base/command_line.h"
#include "protocol/endpoint.h"
#include "protocol/tls.h"
#include "protocol/trainer_trust.h"

namespace volpaint::protocol {

// 127.0.0.0/8, ::1 and "localhost": the connection never leaves this machine.
bool is_loopback_host(const std::string& host);

void declare_server_tls_options(CommandLine& cli);
// The identity to serve with (made on first start), or nothing for plain TCP. Throws naming the
// flag or the identity's file.
std::optional<TlsIdentity> resolve_server_tls(const CommandLine& cli, const HostPort& listen);
// The same from the flags' values (`mode` on|off|auto, `dir` "" for the default), for a server
// started later than the command line was read (the trainer window's toggle).
std::optional<TlsIdentity> resolve_server_tls(const std::string& mode, const std::string& dir,
                                              const HostPort& listen);

void declare_client_tls_options(CommandLine& cli);
// Throws std::invalid_argument naming the flag for a malformed fingerprint or a pin with TLS off.
ClientTls resolve_client_tls(const CommandLine& cli, const HostPort& server);

}  // namespace volpaint::protocol
