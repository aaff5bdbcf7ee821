#pragma once
// Files that hold a secret or decide trust (the trainer's TLS key, a renderer's known trainers),
// checked as ssh checks its own: opened without following a symbolic link, a regular file owned
// by this user and writable by nobody else (a key readable by nobody else either), in a folder
// nobody else may write to. Every refusal names the file, what is wrong and the command that
// fixes it; file names are quoted through log_safe (protocol/log_text.h).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace volpaint::protocol {

enum class Readers {
    Anyone,     // trust, not a secret: others may read it, never write it
    OwnerOnly,  // a private key: nobody else may even read it
};

// The file's whole content, at most max_bytes; std::nullopt when it does not exist. Throws
// std::runtime_error for a symbolic link, anything but a regular file, another owner, loose
// permissions, a folder others may write to, or a read error.
std::optional<std::string> read_private_file(const std::filesystem::path& file, Readers readers,
                                             std::size_t max_bytes);

// Appends `text` in one write, creating the file (mode 0600) and its folder (0700) when missing;
// the same checks as read_private_file first, so a link (to /dev/null, or dangling) is refused
// rather than followed.
void append_private_file(const std::filesystem::path& file, std::string_view text);

// Creates `dir` (0700) when missing. An existing one of this user's that others may write to
// (or, with OwnerOnly, enter) is tightened; one of another user's that others may write to
// (other than a sticky folder such as /tmp) is refused. Throws std::runtime_error naming it.
void secure_private_dir(const std::filesystem::path& dir, Readers readers);

// "'PATH'" with every byte log_safe would escape escaped: the form refusals quote a file in.
std::string quoted_path(const std::filesystem::path& path);

}  // namespace volpaint::protocol
