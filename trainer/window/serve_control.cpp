#include "trainer/window/serve_control.h"

#include <unistd.h>

#include <array>
#include <cctype>
#include <string_view>

#include "protocol/server.h"
#include "protocol/tls_options.h"
#include "protocol/token_source.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/weight_server.h"
#include "trainer/window/display_path.h"

namespace volpaint {

namespace {

// Single quotes unless the text is plainly safe for a shell.
std::string shell_word(const std::string& text) {
    bool plain = !text.empty();
    for (char c : text)
        plain &= std::isalnum(static_cast<unsigned char>(c)) ||
                 std::string_view("-_.:/@%+=,~").find(c) != std::string_view::npos;
    if (plain) return text;
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string host_name() {
    std::array<char, 256> name{};
    if (gethostname(name.data(), name.size() - 1) != 0 || name[0] == '\0') return "THIS_PC";
    return name.data();
}

}  // namespace

ServeControl::ServeControl(ServeSettings settings) : settings_(std::move(settings)) {}
ServeControl::~ServeControl() = default;
ServeControl::ServeControl(ServeControl&&) noexcept = default;
ServeControl& ServeControl::operator=(ServeControl&&) noexcept = default;

void ServeControl::start(const Engine& engine) {
    if (server_) return;
    try {
        listen(engine);
        refusal_.clear();
    } catch (const std::exception& e) {
        refusal_ = e.what();
        throw;
    }
}

void ServeControl::listen(const Engine& engine) {
    protocol::ServerOptions options;
    options.listen = settings_.listen;
    token_ = protocol::resolve_token(settings_.token).value_or("");
    options.token = token_;
    options.tls = protocol::resolve_server_tls(settings_.tls, settings_.listen);
    server_ = std::make_unique<WeightServer>(engine, std::move(options));
}

void ServeControl::stop() {
    server_.reset();
}

void ServeControl::publish(const Engine& engine) {
    if (server_) server_->publish(engine);
}

void ServeControl::update_scene(const Engine& engine) {
    if (server_) server_->update_scene(engine);
}

ServeInfo ServeControl::info() const {
    ServeInfo info;
    if (!server_) return info;
    protocol::Server& server = server_->server();
    info.address = server.listen_address();
    info.tls_fingerprint = server.tls_fingerprint();
    TokenHint hint;
    if (!token_.empty()) {
        if (settings_.token.file) {
            hint.file = display_path(*settings_.token.file, home_folder(), std::string::npos);
            info.token = "the first line of " + hint.file + " (copy it to the render PC)";
        } else {
            hint.token = token_;
            info.token = token_;
        }
    }
    info.renderer_command = renderer_command_line(
        reachable_address(settings_.listen, server.port()), hint, info.tls_fingerprint);
    info.status = server_->status();
    return info;
}

std::string renderer_command_line(const protocol::HostPort& connect, const TokenHint& token,
                                  const std::string& tls_fingerprint) {
    std::string line;
    if (token.file.empty() && !token.token.empty())  // in the environment: not shown by ps
        line += std::string(protocol::kTokenEnvironment) + "=" + shell_word(token.token) + " ";
    line += "volpaint-renderer --connect " + shell_word(connect.to_string());
    if (!token.file.empty()) line += " --token-file " + shell_word(token.file);
    const bool tls = !tls_fingerprint.empty();
    const bool renderer_would = !protocol::is_loopback_host(connect.host);  // its --tls auto
    if (tls != renderer_would) line += tls ? " --tls on" : " --tls off";
    if (tls) line += " --tls-fingerprint " + tls_fingerprint;
    return line;
}

protocol::HostPort reachable_address(const protocol::HostPort& listen, std::uint16_t bound_port) {
    const bool any = listen.host == "0.0.0.0" || listen.host == "::" || listen.host.empty();
    return {any ? host_name() : listen.host, bound_port};
}

}  // namespace volpaint
