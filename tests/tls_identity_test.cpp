// The trainer's TLS identity on disk: made once, kept, never silently replaced, and its
// fingerprint in the form users compare by hand.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "protocol/tls.h"
#include "protocol/tls_options.h"
#include "scratch_dir.h"

namespace volpaint::protocol {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void spit(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

std::string error_of(const fs::path& dir) {
    try {
        load_or_create_tls_identity(dir);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST(TlsIdentity, IsMadeOnceKeptPrivateAndReloadedWithTheSameFingerprint) {
    const auto dir = volpaint::testing::scratch_dir() / "tls";
    const auto made = load_or_create_tls_identity(dir);
    EXPECT_TRUE(made.created);
    EXPECT_EQ(made.fingerprint, certificate_fingerprint(made.certificate_pem));
    EXPECT_EQ(made.fingerprint, canonical_fingerprint(made.fingerprint));
    EXPECT_EQ(made.certificate_file, dir / "trainer.crt");
    const auto key_perms = fs::status(dir / "trainer.key").permissions();
    EXPECT_EQ(key_perms & (fs::perms::group_all | fs::perms::others_all), fs::perms::none);
    EXPECT_EQ(fs::status(dir).permissions() & fs::perms::others_all, fs::perms::none);

    const auto again = load_or_create_tls_identity(dir);
    EXPECT_FALSE(again.created);
    EXPECT_EQ(again.fingerprint, made.fingerprint);
    EXPECT_NE(load_or_create_tls_identity(dir / "other").fingerprint, made.fingerprint);
}

TEST(TlsIdentity, ADamagedCertificateIsRefusedByNameAndNotReplaced) {
    const auto dir = volpaint::testing::scratch_dir();
    load_or_create_tls_identity(dir);
    const std::string pem = slurp(dir / "trainer.crt");
    spit(dir / "trainer.crt", pem.substr(0, pem.size() / 2));  // truncated by a full disk
    const auto error = error_of(dir);
    EXPECT_NE(error.find("trainer.crt"), std::string::npos) << error;
    EXPECT_EQ(slurp(dir / "trainer.crt"), pem.substr(0, pem.size() / 2));  // left for the user
}

TEST(TlsIdentity, AKeyMissingBesideItsCertificateIsRefused) {
    const auto dir = volpaint::testing::scratch_dir();
    load_or_create_tls_identity(dir);
    fs::remove(dir / "trainer.key");
    const auto error = error_of(dir);
    EXPECT_NE(error.find("trainer.key"), std::string::npos) << error;
    EXPECT_NE(error.find("missing"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(dir / "trainer.key"));
}

TEST(TlsIdentity, AKeyFromAnotherIdentityIsRefused) {
    const auto dir = volpaint::testing::scratch_dir();
    load_or_create_tls_identity(dir / "a");
    load_or_create_tls_identity(dir / "b");
    fs::copy_file(dir / "b" / "trainer.key", dir / "a" / "trainer.key",
                  fs::copy_options::overwrite_existing);
    const auto error = error_of(dir / "a");
    EXPECT_NE(error.find("is not the key of"), std::string::npos) << error;
}

// A crash between writing the key and the certificate: that certificate was never served, so
// a new one for the same key is made rather than refusing to start.
TEST(TlsIdentity, AKeyWithoutItsCertificateGetsOne) {
    const auto dir = volpaint::testing::scratch_dir();
    const auto first = load_or_create_tls_identity(dir);
    fs::remove(dir / "trainer.crt");
    const auto second = load_or_create_tls_identity(dir);
    EXPECT_TRUE(second.created);
    EXPECT_EQ(second.private_key_pem, first.private_key_pem);
    EXPECT_EQ(load_or_create_tls_identity(dir).fingerprint, second.fingerprint);
}

// As ssh refuses a private key others can read: named with its mode and the fix, not used.
TEST(TlsIdentity, AKeyOthersCanReadIsRefused) {
    const auto dir = volpaint::testing::scratch_dir();
    load_or_create_tls_identity(dir);
    for (const auto mode : {fs::perms(0644), fs::perms(0666), fs::perms(0640)}) {
        fs::permissions(dir / "trainer.key", mode);
        const auto error = error_of(dir);
        char octal[8];
        std::snprintf(octal, sizeof octal, "%04o", static_cast<unsigned>(mode));
        EXPECT_NE(error.find("'" + (dir / "trainer.key").string() + "'"), std::string::npos)
            << error;
        EXPECT_NE(error.find(std::string("permissions ") + octal + " are too open"),
                  std::string::npos)
            << error;
        EXPECT_NE(error.find("chmod 600 '" + (dir / "trainer.key").string() + "'"),
                  std::string::npos)
            << error;
    }
    fs::permissions(dir / "trainer.key", fs::perms(0600));
    EXPECT_EQ(error_of(dir), "");
}

TEST(TlsIdentity, AKeyThatIsALinkIsRefused) {
    const auto dir = volpaint::testing::scratch_dir();
    load_or_create_tls_identity(dir / "real");
    load_or_create_tls_identity(dir / "linked");
    fs::remove(dir / "linked" / "trainer.key");
    fs::create_symlink(dir / "real" / "trainer.key", dir / "linked" / "trainer.key");
    const auto error = error_of(dir / "linked");
    EXPECT_NE(error.find("is a symbolic link"), std::string::npos) << error;
}

// A folder others may enter or write to, made before (or by hand): tightened to 0700.
TEST(TlsIdentity, ALooseFolderIsTightened) {
    const auto dir = volpaint::testing::scratch_dir() / "tls";
    fs::create_directories(dir);
    fs::permissions(dir, fs::perms(0777));
    load_or_create_tls_identity(dir);
    EXPECT_EQ(fs::status(dir).permissions() & fs::perms(077), fs::perms::none);
    fs::permissions(dir, fs::perms(0755));
    EXPECT_FALSE(load_or_create_tls_identity(dir).created);
    EXPECT_EQ(fs::status(dir).permissions() & fs::perms(077), fs::perms::none);
}

TEST(TlsFingerprint, TakesTheFormsUsersTypeAndRefusesOthers) {
    const std::string canonical =
        "SHA256:4F:E1:60:BF:DD:DD:AB:F7:ED:65:00:79:38:39:5B:E1:E2:FF:07:28:83:83:8D:2C:65:02:64:"
        "3B:89:62:6E:39";
    EXPECT_EQ(canonical_fingerprint(canonical), canonical);
    EXPECT_EQ(
        canonical_fingerprint("4fe160bfddddabf7ed65007938395be1e2ff072883838d2c6502643b89626e39"),
        canonical);
    EXPECT_EQ(canonical_fingerprint("sha256:4f:e1:60:bf:dd:dd:ab:f7:ed:65:00:79:38:39:5b:e1:e2:ff:"
                                    "07:28:83:83:8d:2c:65:02:64:3b:89:62:6e:39"),
              canonical);
    EXPECT_THROW(canonical_fingerprint("SHA256:4F:E1"), std::invalid_argument);
    EXPECT_THROW(canonical_fingerprint(canonical.substr(0, canonical.size() - 1) + "G"),
                 std::invalid_argument);
    EXPECT_THROW(canonical_fingerprint(""), std::invalid_argument);
}

TEST(TlsOptions, AutoMeansTlsExactlyWhenTheAddressLeavesThisMachine) {
    EXPECT_TRUE(is_loopback_host("127.0.0.1"));
    EXPECT_TRUE(is_loopback_host("127.8.0.3"));
    EXPECT_TRUE(is_loopback_host("::1"));
    EXPECT_TRUE(is_loopback_host("localhost"));
    EXPECT_FALSE(is_loopback_host("0.0.0.0"));  // every interface: reachable from others
    EXPECT_FALSE(is_loopback_host("10.77.0.1"));
    EXPECT_FALSE(is_loopback_host("trainer.lab"));

    const auto client_tls = [](const std::vector<std::string>& args, const HostPort& server) {
        cli::Program cli("t", "t");
        TlsFlags flags;
        declare_client_tls_options(cli, flags);
        EXPECT_TRUE(cli.parse(args));
        return resolve_client_tls(flags, server);
    };
    EXPECT_FALSE(client_tls({"--tls-known-trainers", "kt"}, {"127.0.0.1", 1}).enabled);
    const auto remote = client_tls({"--tls-known-trainers", "kt"}, {"10.77.0.1", 1});
    EXPECT_TRUE(remote.enabled);
    EXPECT_EQ(remote.known_trainers, fs::path("kt"));

    EXPECT_THROW(
        client_tls({"--tls", "off", "--tls-fingerprint", std::string(64, 'a')}, {"10.77.0.1", 1}),
        std::invalid_argument);
    try {
        client_tls({"--tls", "maybe"}, {"10.77.0.1", 1});
        ADD_FAILURE() << "--tls maybe accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("--tls"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("maybe"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace volpaint::protocol
