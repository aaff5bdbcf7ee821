#include "protocol/tls_options.h"

#include <stdexcept>

#include <asio/ip/address.hpp>

#include "common/base/user_dirs.h"

namespace volpaint::protocol {

namespace {

bool tls_wanted(const std::string& mode, const std::string& host) {
    if (mode == "on") return true;
    if (mode == "off") return false;
    if (mode == "auto") return !is_loopback_host(host);
    throw std::invalid_argument("--tls: '" + mode + "' is not one of on, off, auto");
}

// The user's config folder, or an error that names the flag that replaces it.
std::filesystem::path config_file(const std::string& name, const char* flag) {
    try {
        return user_config_dir() / name;
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string(e.what()) + ": " + flag);
    }
}

const char* kTlsHelp = "TLS: on, off, or auto (on unless the address is loopback)";

}  // namespace

bool is_loopback_host(const std::string& host) {
    if (host == "localhost") return true;
    asio::error_code ec;
    const auto address = asio::ip::make_address(host, ec);
    return !ec && address.is_loopback();
}

void declare_server_tls_options(CommandLine& cli) {
    cli.option("tls", "on|off|auto", kTlsHelp, "auto");
    cli.option("tls-dir", "DIR",
               "where the TLS identity is kept (made on first start; default: "
               "$XDG_CONFIG_HOME/volpaint/tls)");
}

std::optional<TlsIdentity> resolve_server_tls(const CommandLine& cli, const HostPort& listen) {
    return resolve_server_tls(cli.get("tls"), cli.has("tls-dir") ? cli.get("tls-dir") : "", listen);
}

std::optional<TlsIdentity> resolve_server_tls(const std::string& mode, const std::string& dir,
                                              const HostPort& listen) {
    if (!tls_wanted(mode, listen.host)) return std::nullopt;
    return load_or_create_tls_identity(dir.empty() ? config_file("tls", "--tls-dir")
                                                   : std::filesystem::path(dir));
}

void declare_client_tls_options(CommandLine& cli) {
    cli.option("tls", "on|off|auto", kTlsHelp, "auto");
    cli.option("tls-fingerprint", "FP",
               "the trainer's certificate fingerprint, as it prints it (SHA256:AB:CD:...)");
    cli.option("tls-known-trainers", "FILE",
               "without --tls-fingerprint: trust a trainer's first certificate and keep it here "
               "(default: $XDG_CONFIG_HOME/volpaint/known_trainers)");
}

ClientTls resolve_client_tls(const CommandLine& cli, const HostPort& server) {
    ClientTls tls;
    tls.enabled = tls_wanted(cli.get("tls"), server.host);
    if (cli.has("tls-fingerprint")) {
        if (!tls.enabled)
            throw std::invalid_argument("--tls-fingerprint: TLS is off for " + server.to_string() +
                                        " (add --tls on)");
        try {
            tls.fingerprint = canonical_fingerprint(cli.get("tls-fingerprint"));
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(std::string("--tls-fingerprint: ") + e.what());
        }
    }
    if (tls.enabled && tls.fingerprint.empty())
        tls.known_trainers = cli.has("tls-known-trainers")
                                 ? std::filesystem::path(cli.get("tls-known-trainers"))
                                 : config_file("known_trainers", "--tls-known-trainers");
    return tls;
}

}  // namespace volpaint::protocol
