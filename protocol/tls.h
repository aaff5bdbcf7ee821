#pragma once
// The one adapter over OpenSSL: the trainer's self-signed identity, SHA-256 fingerprints, and the
// TLS contexts Asio's SSL streams run on. A trainer reachable from other machines keeps one
// identity (made on first start, kept in a private folder) so renderers can pin its fingerprint;
// there is no certificate authority to trust, only that fingerprint.
#include <filesystem>
#include <memory>
#include <string>

namespace asio::ssl {
class context;
}
struct ssl_st;

namespace volpaint::protocol {

struct TlsIdentity {
    std::string certificate_pem, private_key_pem;
    std::string fingerprint;                 // "SHA256:AB:CD:..." of the certificate (DER)
    std::filesystem::path certificate_file;  // where it is kept
    bool created = false;                    // made by this call (first start)
};

// Loads DIR/trainer.crt and DIR/trainer.key, or makes both (P-256 key, self-signed, 10 years)
// when neither exists (and the certificate alone when only the key was written: a crash between
// the two). Throws std::runtime_error naming the file for a key missing beside its certificate,
// an unreadable, malformed or mismatched pair: a new identity would silently change the
// fingerprint renderers pinned, so it is never made over a damaged one.
TlsIdentity load_or_create_tls_identity(const std::filesystem::path& dir);

// "SHA256:" then 32 upper-case hex bytes joined by ':', the form `openssl x509 -fingerprint
// -sha256` prints, so a user can check it by hand.
std::string certificate_fingerprint(const std::string& certificate_pem);

// A fingerprint as a user may type it (any case, with or without ':' and the "SHA256:" prefix)
// in canonical form. Throws std::invalid_argument for anything but 32 hex bytes.
std::string canonical_fingerprint(const std::string& text);

// TLS 1.3 only: both ends are volpaint, nothing older needs to be spoken.
std::unique_ptr<asio::ssl::context> make_server_tls_context(const TlsIdentity& identity);
// No chain verification: the trainer's certificate is self-signed and its fingerprint is checked
// by the caller after the handshake, before anything (the token) is sent.
std::unique_ptr<asio::ssl::context> make_client_tls_context();

// The fingerprint of the certificate the peer presented in a finished handshake; "" if none.
std::string peer_fingerprint(ssl_st* ssl);

}  // namespace volpaint::protocol
