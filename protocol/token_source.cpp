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

std::optional<std::string> flag_value(const CommandLine& cli, const char* name) {
    return cli.has(name) ? std::optional(cli.get(name)) : std::nullopt;
}
}  // namespace

void declare_token_options(CommandLine& cli, const std::string& role) {
    cli.option("token", "T",
               role + " token (visible in ps: prefer --token-file or $" + kTokenEnvironment + ")");
    cli.option("token-file", "PATH", role + " token, the first line of PATH");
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

std::optional<std::string> resolve_token(const CommandLine& cli) {
    const char* environment = std::getenv(kTokenEnvironment);
    return resolve_token(flag_value(cli, "token"), flag_value(cli, "token-file"),
                         environment ? std::optional<std::string>(environment) : std::nullopt);
}

}  // namespace volpaint::protocol
