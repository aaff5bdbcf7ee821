#pragma once
// Where a program's access token comes from. `--token T` is visible to every user in `ps`, so a
// token can also be read from a file (`--token-file PATH`: its first line) or from the environment
// (VOLPAINT_TOKEN). One place declares the flags and resolves them for the trainer, the renderer
// and the probe.
#include <optional>
#include <string>

#include "common/base/cli.h"

namespace volpaint::protocol {

inline constexpr const char* kTokenEnvironment = "VOLPAINT_TOKEN";

// What --token and --token-file said, if given.
struct TokenFlags {
    std::optional<std::string> token, file;
};

// Declares --token and --token-file bound to `flags`; `role` completes their help ("renderers
// must present", "the trainer's").
void declare_token_options(cli::Program& cli, TokenFlags& flags, const std::string& role);

// --token-file, else --token, else $VOLPAINT_TOKEN, else none. Throws std::invalid_argument naming
// the file when it cannot be read, is empty, or when both flags are given.
std::optional<std::string> resolve_token(const TokenFlags& flags);

// The same from its parts, for tests: `environment` is the variable's value, if set.
std::optional<std::string> resolve_token(const std::optional<std::string>& flag,
                                         const std::optional<std::string>& file,
                                         const std::optional<std::string>& environment);

}  // namespace volpaint::protocol
