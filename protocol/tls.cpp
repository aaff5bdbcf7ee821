#include "protocol/tls.h"

#include <array>
#include <cctype>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <asio/ssl.hpp>

#include "common/base/file_bytes.h"
#include "protocol/log_text.h"
#include "protocol/private_file.h"

namespace volpaint::protocol {

namespace {

struct Free {
    void operator()(X509* p) const { X509_free(p); }
    void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
    void operator()(BIO* p) const { BIO_free(p); }
};
using X509Ptr = std::unique_ptr<X509, Free>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Free>;
using BioPtr = std::unique_ptr<BIO, Free>;

constexpr const char* kCertificateName = "trainer.crt";
constexpr const char* kKeyName = "trainer.key";
constexpr long kValiditySeconds = 10L * 365 * 24 * 3600;

std::string openssl_reason() {
    const unsigned long e = ERR_get_error();
    ERR_clear_error();
    if (e == 0) return "unknown OpenSSL error";
    std::array<char, 256> text{};
    ERR_error_string_n(e, text.data(), text.size());
    return text.data();
}

[[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(what + ": " + openssl_reason());
}

BioPtr memory_bio(const std::string& bytes) {
    BioPtr bio(BIO_new_mem_buf(bytes.data(), static_cast<int>(bytes.size())));
    if (!bio) fail("TLS: out of memory");
    return bio;
}

std::string bio_text(BIO* bio) {
    char* data = nullptr;
    const long n = BIO_get_mem_data(bio, &data);
    return std::string(data, static_cast<std::size_t>(n));
}

X509Ptr parse_certificate(const std::string& pem, const std::string& where) {
    auto bio = memory_bio(pem);
    X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
    if (!cert) fail(where + ": not a PEM certificate");
    return cert;
}

KeyPtr parse_key(const std::string& pem, const std::string& where) {
    auto bio = memory_bio(pem);
    KeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key) fail(where + ": not a PEM private key");
    return key;
}

std::string fingerprint_of(X509* cert) {
    std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
    unsigned int n = 0;
    if (!X509_digest(cert, EVP_sha256(), md.data(), &n)) fail("TLS: cannot hash a certificate");
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string text = "SHA256";
    for (unsigned int i = 0; i < n; ++i) {
        text += ':';
        text += kHex[md[i] >> 4];
        text += kHex[md[i] & 15];
    }
    return text;
}

KeyPtr make_key() {
    KeyPtr key(EVP_EC_gen("P-256"));
    if (!key) fail("TLS: cannot make a P-256 key");
    return key;
}

X509Ptr make_self_signed(EVP_PKEY* key) {
    X509Ptr cert(X509_new());
    if (!cert) fail("TLS: out of memory");
    std::uint64_t serial = 0;
    RAND_bytes(reinterpret_cast<unsigned char*>(&serial), sizeof serial);
    X509_NAME* name = X509_get_subject_name(cert.get());
    const auto* cn = reinterpret_cast<const unsigned char*>("volpaint-trainer");
    const bool ok = X509_set_version(cert.get(), 2) &&
                    ASN1_INTEGER_set_uint64(X509_get_serialNumber(cert.get()), serial >> 1) &&
                    X509_gmtime_adj(X509_getm_notBefore(cert.get()), 0) &&
                    X509_gmtime_adj(X509_getm_notAfter(cert.get()), kValiditySeconds) &&
                    X509_set_pubkey(cert.get(), key) &&
                    X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC, cn, -1, -1, 0) &&
                    X509_set_issuer_name(cert.get(), name) &&
                    X509_sign(cert.get(), key, EVP_sha256()) > 0;
    if (!ok) fail("TLS: cannot make a self-signed certificate");
    return cert;
}

std::string certificate_pem_of(X509* cert) {
    BioPtr bio(BIO_new(BIO_s_mem()));
    if (!bio || !PEM_write_bio_X509(bio.get(), cert)) fail("TLS: cannot write a certificate");
    return bio_text(bio.get());
}

std::string key_pem_of(EVP_PKEY* key) {
    BioPtr bio(BIO_new(BIO_s_mem()));
    if (!bio || !PEM_write_bio_PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr))
        fail("TLS: cannot write a private key");
    return bio_text(bio.get());
}

// A PEM certificate or key is a few hundred bytes; anything near this is not one.
constexpr std::uint64_t kMaxPemBytes = 1 << 20;

std::string read_pem(const std::filesystem::path& path) {
    const std::vector<std::uint8_t> bytes = read_file_bytes(path.string(), kMaxPemBytes);
    return {bytes.begin(), bytes.end()};
}

// As ssh reads a private key: a key others can read is refused, naming the chmod that fixes it.
std::string read_private_key(const std::filesystem::path& path) {
    try {
        auto text = read_private_file(path, Readers::OwnerOnly, kMaxPemBytes);
        if (!text) throw std::runtime_error(quoted_path(path) + ": missing");
        return *std::move(text);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string("TLS identity ") + e.what());
    }
}

// Readable by its owner only; written beside and renamed, as every file the project writes.
void write_private_file(const std::filesystem::path& path, const std::string& text) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
    write_file_atomically(path.string(), {bytes, text.size()}, false, 0600);
}

TlsIdentity load_identity(const std::filesystem::path& cert_file,
                          const std::filesystem::path& key_file) {
    TlsIdentity id;
    id.certificate_pem = read_pem(cert_file);
    id.private_key_pem = read_private_key(key_file);
    const auto cert =
        parse_certificate(id.certificate_pem, "TLS identity " + quoted_path(cert_file));
    const auto key = parse_key(id.private_key_pem, "TLS identity " + quoted_path(key_file));
    if (X509_check_private_key(cert.get(), key.get()) != 1)
        throw std::runtime_error("TLS identity: " + quoted_path(key_file) + " is not the key of " +
                                 quoted_path(cert_file));
    id.fingerprint = fingerprint_of(cert.get());
    id.certificate_file = cert_file;
    return id;
}

// With `key` given (a key kept without its certificate: a crash between the two writes), the
// certificate is made for it; that certificate was never served, so nobody pinned it.
TlsIdentity create_identity(const std::filesystem::path& cert_file,
                            const std::filesystem::path& key_file, KeyPtr key) {
    const bool new_key = !key;
    if (new_key) key = make_key();
    const auto cert = make_self_signed(key.get());
    TlsIdentity id{certificate_pem_of(cert.get()), key_pem_of(key.get()),
                   fingerprint_of(cert.get()), cert_file, true};
    if (new_key) write_private_file(key_file, id.private_key_pem);  // the key first: then a
    write_private_file(cert_file, id.certificate_pem);  // crash leaves the recoverable half
    return id;
}

}  // namespace

TlsIdentity load_or_create_tls_identity(const std::filesystem::path& dir) {
    const auto cert_file = dir / kCertificateName, key_file = dir / kKeyName;
    try {
        secure_private_dir(dir, Readers::OwnerOnly);  // made 0700, or a loose one tightened
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string("TLS identity folder ") + e.what());
    }
    const bool has_cert = std::filesystem::exists(cert_file);
    const bool has_key = std::filesystem::exists(key_file);
    if (has_cert && has_key) return load_identity(cert_file, key_file);
    if (!has_cert && !has_key) return create_identity(cert_file, key_file, nullptr);
    if (has_key) {
        const std::string where = "TLS identity " + quoted_path(key_file);
        return create_identity(cert_file, key_file, parse_key(read_private_key(key_file), where));
    }
    throw std::runtime_error("TLS identity: " + quoted_path(key_file) +
                             " is missing beside its certificate; restore it, or delete " +
                             quoted_path(cert_file) +
                             " to make a new identity (renderers must then trust it anew)");
}

std::string certificate_fingerprint(const std::string& certificate_pem) {
    return fingerprint_of(parse_certificate(certificate_pem, "TLS certificate").get());
}

std::string canonical_fingerprint(const std::string& text) {
    std::string body = text;
    if (body.size() > 7 &&
        (body.compare(0, 7, "SHA256:") == 0 || body.compare(0, 7, "sha256:") == 0))
        body = body.substr(7);
    std::string hex;
    for (char c : body) {
        if (c == ':') continue;
        if (!std::isxdigit(static_cast<unsigned char>(c)))
            throw std::invalid_argument("fingerprint '" + log_safe(text) + "': '" +
                                        log_safe(std::string(1, c)) + "' is not a hex digit");
        hex += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    if (hex.size() != 64)
        throw std::invalid_argument("fingerprint '" + log_safe(text) +
                                    "': " + std::to_string(hex.size() / 2) +
                                    " bytes, a SHA-256 fingerprint has 32");
    std::string canonical = "SHA256";
    for (std::size_t i = 0; i < hex.size(); i += 2) canonical.append(":").append(hex, i, 2);
    return canonical;
}

std::unique_ptr<asio::ssl::context> make_server_tls_context(const TlsIdentity& identity) {
    auto context = std::make_unique<asio::ssl::context>(asio::ssl::context::tls_server);
    SSL_CTX_set_min_proto_version(context->native_handle(), TLS1_3_VERSION);
    context->use_certificate_chain(asio::buffer(identity.certificate_pem));
    context->use_private_key(asio::buffer(identity.private_key_pem), asio::ssl::context::pem);
    return context;
}

std::unique_ptr<asio::ssl::context> make_client_tls_context() {
    auto context = std::make_unique<asio::ssl::context>(asio::ssl::context::tls_client);
    SSL_CTX_set_min_proto_version(context->native_handle(), TLS1_3_VERSION);
    context->set_verify_mode(asio::ssl::verify_none);
    return context;
}

std::string peer_fingerprint(ssl_st* ssl) {
    X509Ptr cert(SSL_get1_peer_certificate(ssl));
    return cert ? fingerprint_of(cert.get()) : std::string();
}

}  // namespace volpaint::protocol
