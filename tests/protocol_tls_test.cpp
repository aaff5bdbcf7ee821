// The wire over TLS, on real sockets: a pinned or first-trusted certificate lets a renderer in;
// any other is refused before the token is sent; a recording proxy between the two shows what
// TLS keeps off the wire; plain and TLS ends that meet say so; TLS handshakes count against the
// handshake budget like silent connections do.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <list>
#include <mutex>

#include "common/volume/volume_hash.h"
#include "protocol/log_text.h"
#include "protocol/tls.h"
#include "protocol_test_support.h"
#include "scratch_dir.h"
#include "tests/volume_values.h"

namespace volpaint::protocol {
namespace {

using namespace testing;
namespace fs = std::filesystem;

// Accepts on an ephemeral loopback port, forwards each connection to `target` and keeps every
// byte the client sent: what an eavesdropper on the network would see.
class RecordingProxy {
  public:
    explicit RecordingProxy(std::uint16_t target)
        : target_(target), acceptor_(io_, {asio::ip::make_address("127.0.0.1"), 0}) {
        accept();
        thread_ = std::thread([this] { io_.run(); });
    }
    ~RecordingProxy() {
        asio::post(io_, [this] {
            acceptor_.close();
            for (auto& link : links_) {
                asio::error_code ignored;
                link->client.close(ignored);
                link->server.close(ignored);
            }
            io_.stop();
        });
        thread_.join();
    }
    std::uint16_t port() const { return acceptor_.local_endpoint().port(); }
    std::string sent_by_clients() const {
        std::lock_guard lock(mutex_);
        return recorded_;
    }

  private:
    struct Link {
        explicit Link(asio::io_context& io) : client(io), server(io) {}
        asio::ip::tcp::socket client, server;
        std::array<char, 65536> up{}, down{};
    };

    void accept() {
        acceptor_.async_accept([this](const asio::error_code& ec, asio::ip::tcp::socket s) {
            if (ec) return;
            auto link = std::make_shared<Link>(io_);
            link->client = std::move(s);
            asio::error_code failed;
            link->server.connect({asio::ip::make_address("127.0.0.1"), target_}, failed);
            if (!failed) {
                links_.push_back(link);
                pump(link, link->client, link->server, link->up, true);
                pump(link, link->server, link->client, link->down, false);
            }
            accept();
        });
    }

    void pump(std::shared_ptr<Link> link, asio::ip::tcp::socket& from, asio::ip::tcp::socket& to,
              std::array<char, 65536>& buffer, bool record) {
        from.async_read_some(asio::buffer(buffer), [=, this, &from, &to, &buffer](
                                                       const asio::error_code& ec, std::size_t n) {
            asio::error_code ignored;
            if (ec) return (void)to.shutdown(asio::ip::tcp::socket::shutdown_send, ignored);
            if (record) {
                std::lock_guard lock(mutex_);
                recorded_.append(buffer.data(), n);
            }
            asio::async_write(
                to, asio::buffer(buffer.data(), n),
                [=, this, &from, &to, &buffer](const asio::error_code& e, std::size_t) {
                    if (!e) pump(link, from, to, buffer, record);
                });
        });
    }

    std::uint16_t target_;
    asio::io_context io_;
    asio::ip::tcp::acceptor acceptor_;
    std::list<std::shared_ptr<Link>> links_;
    mutable std::mutex mutex_;
    std::string recorded_;
    std::thread thread_;
};

constexpr const char* kToken = "token-that-must-not-cross-in-clear-7391";

ServerOptions tls_server_options(LogSink& log, const fs::path& identity_dir,
                                 std::uint16_t port = 0) {
    auto o = fast_server_options(log, port);
    o.token = kToken;
    o.tls = load_or_create_tls_identity(identity_dir);
    return o;
}

ClientOptions pinned_client(std::uint16_t port, const std::string& fingerprint) {
    auto o = fast_client_options(port, kToken);
    o.tls.enabled = true;
    o.tls.fingerprint = fingerprint;
    return o;
}

bool gets_weights(Client& client, std::uint64_t generation = 1) {
    return poll_until(client, [&] { return client.weights_generation() == generation; });
}

TEST(ProtocolTls, APinnedRendererIsServedAndTheTokenNeverCrossesInClear) {
    LogSink log;
    const auto dir = volpaint::testing::scratch_dir();
    Server server(tls_server_options(log, dir / "tls"));
    server.publish({make_weights(1, 1)});
    RecordingProxy proxy(server.port());
    Client client(pinned_client(proxy.port(), server.tls_fingerprint()));
    ASSERT_TRUE(gets_weights(client)) << client.last_error() << "\n" << log.text();
    EXPECT_EQ(server.stats().handshakes, 1u);
    const auto wire = proxy.sent_by_clients();
    EXPECT_GT(wire.size(), 200u);  // a TLS ClientHello at least: the proxy did see the traffic
    EXPECT_EQ(wire.find(kToken), std::string::npos);
    EXPECT_EQ(wire.find("volpaint-renderer"), std::string::npos);  // nor the HELLO at all
}

// The control for the test above: the same proxy does see a plain connection's token.
TEST(ProtocolTls, PlainTcpCarriesTheTokenInClearAsTheReadmeSays) {
    LogSink log;
    auto options = fast_server_options(log);
    options.token = kToken;
    Server server(options);
    server.publish({make_weights(1, 1)});
    RecordingProxy proxy(server.port());
    Client client(fast_client_options(proxy.port(), kToken));
    ASSERT_TRUE(gets_weights(client)) << client.last_error();
    EXPECT_NE(proxy.sent_by_clients().find(kToken), std::string::npos);
}

TEST(ProtocolTls, AWrongFingerprintIsRefusedBeforeTheTokenIsSent) {
    LogSink log;
    const auto dir = volpaint::testing::scratch_dir();
    Server server(tls_server_options(log, dir / "tls"));
    server.publish({make_weights(1, 1)});
    const auto other = load_or_create_tls_identity(dir / "impostor").fingerprint;
    Client client(pinned_client(server.port(), other));
    EXPECT_FALSE(poll_until(
        client, [&] { return client.weights_generation() > 0; }, 1500ms));
    EXPECT_NE(client.state(), ClientState::Connected);
    const auto& error = client.last_error();
    EXPECT_NE(error.find(server.tls_fingerprint()), std::string::npos) << error;
    EXPECT_NE(error.find("not the pinned " + other), std::string::npos) << error;
    EXPECT_NE(error.find("the token was not sent"), std::string::npos) << error;
    EXPECT_GT(client.counters().disconnects, 1u);  // it keeps trying, and keeps refusing
    const auto stats = server.stats();
    EXPECT_EQ(stats.handshakes, 0u);
    EXPECT_EQ(stats.token_failures, 0u);  // no HELLO ever reached the server
}

TEST(ProtocolTls, TrustOnFirstUseRemembersTheTrainerAndRefusesAChangedOne) {
    LogSink log;
    const auto dir = volpaint::testing::scratch_dir();
    const auto known = dir / "config" / "known_trainers";
    auto server = std::make_unique<Server>(tls_server_options(log, dir / "tls"));
    const std::uint16_t port = server->port();
    server->publish({make_weights(1, 1)});
    auto options = fast_client_options(port, kToken);
    options.tls.enabled = true;
    options.tls.known_trainers = known;
    std::vector<std::string> notes;
    options.log = [&](const std::string& line) { notes.push_back(line); };
    {
        Client first(options);
        ASSERT_TRUE(gets_weights(first)) << first.last_error();
        ASSERT_EQ(notes.size(), 1u);
        EXPECT_NE(notes[0].find("on first use"), std::string::npos) << notes[0];
        Client second(options);  // now known: no second note
        ASSERT_TRUE(gets_weights(second)) << second.last_error();
        EXPECT_EQ(notes.size(), 1u);
    }
    std::ifstream in(known);
    std::string host_port, fingerprint;
    in >> host_port >> fingerprint;
    EXPECT_EQ(host_port, "127.0.0.1:" + std::to_string(port));
    EXPECT_EQ(fingerprint, server->tls_fingerprint());

    // Another identity on the same address: a different machine, or a trainer whose keys moved.
    server.reset();
    server = std::make_unique<Server>(tls_server_options(log, dir / "new-tls", port));
    server->publish({make_weights(1, 1)});
    Client after(options);
    EXPECT_FALSE(poll_until(
        after, [&] { return after.weights_generation() > 0; }, 1500ms));
    const auto& error = after.last_error();
    EXPECT_NE(error.find(known.string() + "' line 1"), std::string::npos) << error;
    EXPECT_NE(error.find(server->tls_fingerprint()), std::string::npos) << error;
    EXPECT_NE(error.find("delete that line"), std::string::npos) << error;
    EXPECT_EQ(server->stats().token_failures, 0u);
}

TEST(ProtocolTls, AMalformedKnownTrainersFileIsARefusalNamingItsLine) {
    LogSink log;
    const auto dir = volpaint::testing::scratch_dir();
    Server server(tls_server_options(log, dir / "tls"));
    const auto known = dir / "known_trainers";
    const std::string me = "127.0.0.1:" + std::to_string(server.port());
    std::ofstream(known) << "# trainers this renderer trusts\n" << me << " SHA256:12:34\n";
    auto options = fast_client_options(server.port(), kToken);
    options.tls.enabled = true;
    options.tls.known_trainers = known;
    Client client(options);
    EXPECT_FALSE(poll_until(
        client, [&] { return client.weights_generation() > 0; }, 1000ms));
    EXPECT_NE(client.last_error().find("line 2"), std::string::npos) << client.last_error();
}

// What a renderer trusting by `known` says to a real TLS trainer (nothing: it got in). The
// trainer's identity is kept beside `known`.
struct KnownTrainersRun {
    std::string error;
    std::uint64_t served = 0;  // HELLOs the trainer accepted
};
KnownTrainersRun connect_with_known_trainers(const fs::path& known,
                                             const std::string& content = {}) {
    LogSink log;
    Server server(tls_server_options(log, known.parent_path() / "identity"));
    server.publish({make_weights(1, 1)});
    if (!content.empty()) {
        const std::string me = "127.0.0.1:" + std::to_string(server.port());
        std::ofstream(known) << me << " " << content << "\n";
    }
    auto options = fast_client_options(server.port(), kToken);
    options.tls.enabled = true;
    options.tls.known_trainers = known;
    options.log = [](const std::string&) {};
    Client client(options);
    poll_until(
        client, [&] { return client.weights_generation() > 0 || !client.last_error().empty(); },
        2000ms);
    return {client.last_error(), server.stats().handshakes};
}

void expect_no_raw_control_bytes(const std::string& text) {
    EXPECT_FALSE(std::any_of(text.begin(), text.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    })) << log_safe(text, 1000);
}

// A file others may write decides nothing: refused, naming the file, its mode and the fix.
TEST(ProtocolTls, AKnownTrainersFileOthersMayWriteIsRefused) {
    const auto dir = volpaint::testing::scratch_dir();
    const auto known = dir / "known_trainers";
    std::ofstream(known) << "# trainers this renderer trusts\n";
    fs::permissions(known, fs::perms(0666));
    const auto run = connect_with_known_trainers(known);
    EXPECT_EQ(run.served, 0u);
    EXPECT_NE(run.error.find("'" + known.string() + "'"), std::string::npos) << run.error;
    EXPECT_NE(run.error.find("permissions 0666 are too open"), std::string::npos) << run.error;
    EXPECT_NE(run.error.find("chmod go-w '" + known.string() + "'"), std::string::npos)
        << run.error;
}

// A folder others may write to (they could swap the file): this user's own is tightened.
TEST(ProtocolTls, AWorldWritableKnownTrainersFolderIsTightened) {
    const auto dir = volpaint::testing::scratch_dir() / "open";
    fs::create_directories(dir);
    fs::permissions(dir, fs::perms(0777));
    const auto run = connect_with_known_trainers(dir / "known_trainers");
    EXPECT_EQ(run.served, 1u) << run.error;
    EXPECT_EQ(fs::status(dir).permissions() & fs::perms(022), fs::perms::none);
    EXPECT_EQ(fs::symlink_status(dir / "known_trainers").permissions() & fs::perms(077),
              fs::perms::none);
}

// Appends never follow a link: to /dev/null every connection would be a first one, and a
// dangling one would create its target wherever it points.
TEST(ProtocolTls, AKnownTrainersLinkIsRefusedNotFollowed) {
    const auto dir = volpaint::testing::scratch_dir();
    fs::create_symlink("/dev/null", dir / "to_null");
    auto run = connect_with_known_trainers(dir / "to_null");
    EXPECT_EQ(run.served, 0u);
    EXPECT_NE(run.error.find("is a symbolic link"), std::string::npos) << run.error;
    EXPECT_NE(run.error.find(dir.string() + "/to_null'"), std::string::npos) << run.error;

    fs::create_symlink(dir / "elsewhere", dir / "dangling");
    run = connect_with_known_trainers(dir / "dangling");
    EXPECT_EQ(run.served, 0u);
    EXPECT_NE(run.error.find("is a symbolic link"), std::string::npos) << run.error;
    EXPECT_FALSE(fs::exists(dir / "elsewhere"));
}

// The file's bytes quoted in a refusal are escaped: no ESC or BEL reaches the terminal.
TEST(ProtocolTls, AKnownTrainersRefusalEscapesTheFilesBytes) {
    const auto dir = volpaint::testing::scratch_dir();
    const auto run = connect_with_known_trainers(dir / "known_trainers", "SHA256:\x1b]0;owned\x07");
    EXPECT_EQ(run.served, 0u);
    EXPECT_NE(run.error.find("line 1"), std::string::npos) << log_safe(run.error, 1000);
    EXPECT_NE(run.error.find("\\x1b]0;owned\\x07"), std::string::npos) << log_safe(run.error, 1000);
    expect_no_raw_control_bytes(run.error);
}

TEST(ProtocolTls, PlainAndTlsEndsThatMeetSaySoOnBothSides) {
    LogSink tls_log, plain_log;
    const auto dir = volpaint::testing::scratch_dir();
    Server tls_server(tls_server_options(tls_log, dir / "tls"));
    Client plain(fast_client_options(tls_server.port(), kToken));
    EXPECT_FALSE(poll_until(
        plain, [&] { return plain.weights_generation() > 0; }, 1000ms));
    EXPECT_NE(plain.last_error().find("--tls on"), std::string::npos) << plain.last_error();
    EXPECT_GE(tls_server.stats().tls_failures, 1u);
    EXPECT_NE(tls_log.text().find("TLS handshake with 127.0.0.1"), std::string::npos)
        << tls_log.text();

    Server plain_server(fast_server_options(plain_log));
    Client secure(pinned_client(plain_server.port(), tls_server.tls_fingerprint()));
    EXPECT_FALSE(poll_until(
        secure, [&] { return secure.weights_generation() > 0; }, 1000ms));
    EXPECT_NE(secure.last_error().find("TLS handshake failed"), std::string::npos)
        << secure.last_error();
    EXPECT_NE(secure.last_error().find("--tls off"), std::string::npos) << secure.last_error();
    // It answered with a frame, not a TLS record: the hint says so rather than asking.
    EXPECT_NE(secure.last_error().find("first bytes are not TLS"), std::string::npos)
        << secure.last_error();
}

// A trainer that answers in TLS records, however broken (here a ServerHello claiming 16 MiB),
// speaks TLS: the refusal says what failed, without the hint that the trainer lacks TLS.
TEST(ProtocolTls, ABrokenTlsAnswerGetsNoHintThatTheTrainerLacksTls) {
    asio::io_context io;
    asio::ip::tcp::acceptor acceptor(io, {asio::ip::make_address("127.0.0.1"), 0});
    std::thread liar([&] {
        asio::ip::tcp::socket socket(io);
        acceptor.accept(socket);
        std::array<std::uint8_t, 4096> buffer{};
        asio::error_code ec;
        socket.read_some(asio::buffer(buffer), ec);  // the ClientHello
        const std::array<std::uint8_t, 9> record{0x16, 0x03, 0x03, 0x00, 0x04,
                                                 0x02, 0xff, 0xff, 0xff};
        asio::write(socket, asio::buffer(record), ec);
        while (!ec) socket.read_some(asio::buffer(buffer), ec);  // until the client hangs up
    });
    std::string error;
    {
        Client client(pinned_client(acceptor.local_endpoint().port(), std::string(64, 'A')));
        poll_until(client, [&] { return !client.last_error().empty(); });
        error = client.last_error();
    }
    liar.join();
    EXPECT_NE(error.find("TLS handshake failed"), std::string::npos) << error;
    EXPECT_EQ(error.find("speak TLS"), std::string::npos) << error;
    EXPECT_EQ(error.find("--tls off"), std::string::npos) << error;
}

// Refusals made before the TLS handshake (server full) and after it (wrong token) both reach
// the renderer as the ERROR's reason, over TLS.
TEST(ProtocolTls, RefusalsAreDeliveredOverTls) {
    LogSink log;
    const auto dir = volpaint::testing::scratch_dir();
    auto options = tls_server_options(log, dir / "tls");
    options.max_clients = 1;
    Server server(options);
    server.publish({make_weights(1, 1)});
    Client first(pinned_client(server.port(), server.tls_fingerprint()));
    ASSERT_TRUE(gets_weights(first)) << first.last_error();
    Client second(pinned_client(server.port(), server.tls_fingerprint()));
    EXPECT_TRUE(poll_until({&first, &second}, [&] {
        return second.last_error().find("server_full") != std::string::npos;
    })) << second.last_error();

    Server roomy(tls_server_options(log, dir / "tls"));  // a full server never checks tokens
    auto wrong = pinned_client(roomy.port(), roomy.tls_fingerprint());
    wrong.token = "not-the-token";
    Client guesser(wrong);
    EXPECT_TRUE(poll_until(guesser, [&] {
        return guesser.last_error().find("wrong token") != std::string::npos;
    })) << guesser.last_error();
    EXPECT_GE(roomy.stats().token_failures, 1u);
}

// Connections that open TCP and never start TLS are in the handshake budget like silent plain
// ones: they cannot keep a renderer with the right certificate and token out.
TEST(ProtocolTls, SilentConnectionsCannotLockOutAPinnedRenderer) {
    LogSink log;
    const auto dir = volpaint::testing::scratch_dir();
    auto options = tls_server_options(log, dir / "tls");
    options.handshake_timeout = 10s;  // only the budget may clear them here
    options.max_handshakes = 16;
    options.max_handshakes_per_address = 4;
    Server server(options);
    server.publish({make_weights(1, 1)});
    std::vector<std::unique_ptr<RawPeer>> silent;
    for (int i = 0; i < 60; ++i)
        silent.push_back(
            std::make_unique<RawPeer>(server.port(), "127.0.2." + std::to_string(1 + i % 30)));
    Client client(pinned_client(server.port(), server.tls_fingerprint()));
    EXPECT_TRUE(gets_weights(client)) << client.last_error() << "\n" << log.text();
    EXPECT_LE(server.stats().handshaking, 16u);
    EXPECT_GE(server.stats().handshakes_evicted, 60u - 16u);
}

TEST(ProtocolTls, AVolumeFetchOverTlsArrivesWholeAndHashChecked) {
    LogSink log;
    const auto dir = volpaint::testing::scratch_dir();
    auto volume = std::make_shared<Volume>(Dims{96, 80, 64}, 1, Spacing{1, 1, 1});
    for (std::size_t i = 0; i < volume->floats().size(); ++i)
        volume->floats()[i] = float((i * 2654435761u) % 65521) * 0.01f;
    const VolumeIdentity id = identify_volume(*volume);
    auto options = tls_server_options(log, dir / "tls");
    options.volume_chunk_bytes = 64u << 10;
    Server server(options);
    server.set_scene(make_scene(1, id));
    server.set_volume(volume);
    Client client(pinned_client(server.port(), server.tls_fingerprint()));
    ASSERT_TRUE(poll_until(client, [&] { return client.scene().has_value(); }))
        << client.last_error();
    client.fetch_volume();
    ASSERT_TRUE(poll_until(
        client, [&] { return client.volume_progress().state != FetchState::Fetching; }, 20s));
    ASSERT_EQ(client.volume_progress().state, FetchState::Done) << client.volume_progress().error;
    const auto fetched = client.fetched_volume();
    ASSERT_TRUE(fetched);
    EXPECT_EQ(test::values_of(*fetched), test::values_of(*volume));
}

}  // namespace
}  // namespace volpaint::protocol
