#pragma once
// Whether the certificate a trainer presented in the TLS handshake is that trainer's: decided
// after the handshake and before HELLO, so the token is never sent to an impostor. A renderer
// either pins the fingerprint the trainer printed (--tls-fingerprint), or trusts the first one it
// sees for that HOST:PORT and remembers it, as SSH does with known_hosts; a later change is then
// refused, naming the file and line to edit if the change was intended.
#include <filesystem>
#include <optional>
#include <string>

namespace volpaint::protocol {

struct ClientTls {
    bool enabled = false;
    std::string fingerprint;  // pinned, any form canonical_fingerprint() takes; "" : known_trainers
    std::filesystem::path known_trainers;  // with no pin: trust on first use, kept here
};

struct TrustVerdict {
    bool trusted = false;
    std::string message;  // why not; or, when trusted on first use, a note saying so
};

// `server` is the HOST:PORT the renderer was told to connect to; `presented` the certificate's
// fingerprint. Throws nothing: an unreadable or malformed store is a refusal naming the file.
TrustVerdict judge_trainer(const ClientTls& tls, const std::string& server,
                           const std::string& presented);

// The trust-on-first-use store: one "HOST:PORT SHA256:..." per line, '#' starts a comment.
// Read and appended as ssh treats known_hosts, only stricter (protocol/private_file.h): never
// through a symbolic link, a regular file of this user's that nobody else may write, in a folder
// nobody else may write; anything else is refused by name, with the chmod that fixes it.
class KnownTrainers {
  public:
    explicit KnownTrainers(std::filesystem::path file) : file_(std::move(file)) {}
    struct Entry {
        std::string fingerprint;
        int line = 0;
    };
    // Throws std::runtime_error naming file and line for a malformed line, or the file for
    // loose permissions, a link, another owner.
    std::optional<Entry> find(const std::string& server) const;
    // Appends in one write; creates the file (0600, in a 0700 folder) when missing. Throws
    // naming the file.
    void add(const std::string& server, const std::string& fingerprint) const;
    const std::filesystem::path& file() const { return file_; }

  private:
    std::filesystem::path file_;
};

}  // namespace volpaint::protocol
