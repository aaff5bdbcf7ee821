#include "protocol/token_source.h"

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace volpaint::protocol {

namespace {
std::string first_line_of(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument("token file '" + path + "': cannot open for reading");
    std::string line;
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();  // written on Windows
    if (line.empty())
        throw std::invalid_argument("token file '" + path + "': the first line is empty");
    return line;
}
}  // namespace

void declare_token_options(cli::Program& cli, TokenFlags& flags, const std::string& role) {
    cli::parsed(
        cli, "token", "T", [&flags](const std::string& text) { flags.token = text; },
        role + " token (visible in ps: prefer --token-file or $" + kTokenEnvironment + ")");
    cli::parsed(
        cli, "token-file", "PATH", [&flags](const std::string& path) { flags.file = path; },
        role + " token, the first line of PATH");
}

std::optional<std::string> resolve_token(const std::optional<std::string>& flag,
                                         const std::optional<std::string>& file,
                                         const std::optional<std::string>& environment) {
    if (flag && file) throw std::invalid_argument("give --token or --token-file, not both");
    if (file) return first_line_of(*file);
    if (flag) return flag;
    if (environment && !environment->empty()) return environment;
    return std::nullopt;
}

std::optional<std::string> resolve_token(const TokenFlags& flags) {
    const char* environment = std::getenv(kTokenEnvironment);
    return resolve_token(flags.token, flags.file,
                         environment ? std::optional<std::string>(environment) : std::nullopt);
}

}  // namespace volpaint::protocol
