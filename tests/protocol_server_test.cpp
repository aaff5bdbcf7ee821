// The server against hand-driven peers on 127.0.0.1: every message over a real socket, and every
// kind of bad peer answered with ERROR and dropped while a well-behaved client carries on.
#include <gtest/gtest.h>

#include "common/volume/volume_hash.h"
#include "protocol/source_description.h"
#include "protocol_test_support.h"
#include "tests/volume_values.h"

namespace volpaint::protocol {
namespace {

using namespace testing;

std::shared_ptr<Volume> make_volume(Dims dims) {
    auto v = std::make_shared<Volume>(dims, 1, Spacing{1, 1, 1});
    for (std::size_t i = 0; i < v->floats().size(); ++i) v->floats()[i] = float(i % 4099) * 0.5f;
    return v;
}

TEST(ProtocolServer, StartUpSaysWhereItListensAndBindsLoopbackByDefault) {
    LogSink log;
    ServerOptions options;
    options.listen.port = 0;
    options.log = log.callback();
    {
        Server open_server(options);
        EXPECT_NE(open_server.port(), 0);
        EXPECT_EQ(open_server.listen_address(), "127.0.0.1:" + std::to_string(open_server.port()));
        EXPECT_FALSE(open_server.token_required());
    }
    options.token = "t";
    Server guarded(options);
    EXPECT_TRUE(guarded.token_required());
    const std::string text = log.text();
    EXPECT_NE(text.find("listening on 127.0.0.1:"), std::string::npos) << text;
    EXPECT_NE(text.find("no token required"), std::string::npos) << text;
    EXPECT_NE(text.find("token required"), std::string::npos) << text;
    // The port is taken now: a second server says which address it could not have.
    options.listen.port = guarded.port();
    try {
        Server clash(options);
        ADD_FAILURE() << "bound twice";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(guarded.listen_address()), std::string::npos);
    }
}

TEST(ProtocolServer, EveryMessageRoundTripsOverASocket) {
    LogSink log;
    Server server(fast_server_options(log));
    const auto volume = make_volume({20, 10, 5});
    const Scene scene = make_scene(3, identify_volume(*volume));
    server.set_scene(scene);
    server.set_volume(volume);
    const std::vector<WeightSet> sets{make_weights(1, 11), make_weights(2, 4, 42, 8)};
    const auto generation = server.publish(sets);

    RawPeer peer(server.port());
    peer.hello();
    auto welcome = peer.read_frame();
    ASSERT_TRUE(welcome);
    EXPECT_EQ(decode_welcome(*welcome).server, "volpaint-trainer");
    auto scene_frame = peer.read_frame();
    ASSERT_TRUE(scene_frame);
    EXPECT_EQ(decode_scene(*scene_frame), scene);
    auto source_frame = peer.read_frame();  // the volume, brick by brick (float32, one level)
    ASSERT_TRUE(source_frame);
    const auto source = decode_source(*source_frame);
    EXPECT_EQ(source.id, volume_hash(*volume));
    ASSERT_EQ(source.layout.levels.size(), 1u);
    EXPECT_EQ(source.layout.dims(), volume->dims());

    peer.send(encode_get_weights(0));
    auto weights = peer.read_frame();
    ASSERT_TRUE(weights);
    const auto w = decode_weights(*weights);
    EXPECT_EQ(w.generation, generation);
    EXPECT_EQ(w.sets, sets);

    peer.send(encode_get_weights(generation));  // nothing newer: NOT_MODIFIED after keepalive
    auto not_modified = peer.read_frame();
    ASSERT_TRUE(not_modified);
    EXPECT_EQ(decode_not_modified(*not_modified), generation);

    const std::uint64_t hash = volume_hash(*volume);
    peer.send(encode(VolumeRequest{hash, 100, 400}));
    auto chunk_frame = peer.read_frame();
    ASSERT_TRUE(chunk_frame);
    const auto chunk = decode_volume_chunk(*chunk_frame);
    EXPECT_EQ(chunk.offset, 100u);
    EXPECT_EQ(chunk.total, test::values_of(*volume).size() * 4);
    ASSERT_EQ(chunk.bytes.size(), 400u);
    EXPECT_EQ(
        std::memcmp(chunk.bytes.data(),
                    reinterpret_cast<const std::uint8_t*>(volume->floats().data()) + 100, 400),
        0);

    // A request for another volume is refused without closing the connection.
    peer.send(encode(VolumeRequest{hash ^ 1, 0, 0}));
    auto unavailable = peer.read_frame();
    ASSERT_TRUE(unavailable);
    const auto e = decode_error(*unavailable);
    EXPECT_EQ(e.code, "volume_unavailable");
    EXPECT_FALSE(e.fatal);
    peer.send(encode(ErrorMessage{"client_note", "non-fatal notes are logged", false}));
    peer.send(encode_get_weights(0));
    EXPECT_TRUE(peer.read_frame_of(MessageType::Weights));
}

// A bad peer and a good client at the same time; the good one must not notice.
class ProtocolBadPeer : public ::testing::Test {
  protected:
    void start(std::string token = {}) {
        auto options = fast_server_options(log_);
        options.token = token;
        server_ = std::make_unique<Server>(options);
        server_->set_scene(make_scene(1));
        server_->publish({make_weights(1, 1)});
        good_ = std::make_unique<Client>(fast_client_options(server_->port(), token));
        ASSERT_TRUE(poll_until(*good_, [&] { return good_->weights_generation() == 1; }))
            << good_->last_error();
    }
    void SetUp() override { start(); }

    // Answered with this ERROR code, then closed, and the good client still gets a new version.
    void expect_refused(RawPeer& peer, const std::string& code) {
        auto error = peer.read_frame_of(MessageType::Error);
        ASSERT_TRUE(error) << "no ERROR; server log:\n" << log_.text();
        const auto e = decode_error(*error);
        EXPECT_EQ(e.code, code) << e.reason;
        EXPECT_TRUE(e.fatal);
        EXPECT_FALSE(e.reason.empty());
        EXPECT_TRUE(peer.closed_by_server());
        expect_good_client_unaffected();
    }
    void expect_good_client_unaffected() {
        const auto generation = server_->publish({make_weights(1, 100)});
        EXPECT_TRUE(poll_until(*good_, [&] { return good_->weights_generation() == generation; }));
        EXPECT_EQ(good_->state(), ClientState::Connected);
        EXPECT_EQ(good_->counters().disconnects, 0u) << good_->last_error();
    }

    LogSink log_;
    std::unique_ptr<Server> server_;
    std::unique_ptr<Client> good_;
};

TEST_F(ProtocolBadPeer, GarbageBytes) {
    RawPeer peer(server_->port());
    peer.send_text("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
    expect_refused(peer, "bad_magic");
}

TEST_F(ProtocolBadPeer, WrongMagic) {
    RawPeer peer(server_->port());
    auto hello = encode(Hello{});
    hello[3] = 'X';
    peer.send(hello);
    expect_refused(peer, "bad_magic");
}

TEST_F(ProtocolBadPeer, WrongCrc) {
    RawPeer peer(server_->port());
    auto hello = encode(Hello{});
    hello[12] ^= 1;
    peer.send(hello);
    expect_refused(peer, "bad_crc");
}

TEST_F(ProtocolBadPeer, LengthOverTheMaximum) {
    RawPeer peer(server_->port());
    const auto header = encode_header(MessageType::Hello, 1u << 30, 0);
    peer.send({header.begin(), header.end()});  // refused before any payload arrives
    expect_refused(peer, "frame_too_large");
}

TEST_F(ProtocolBadPeer, TruncatedFrame) {
    RawPeer peer(server_->port());
    auto hello = encode(Hello{});
    hello.resize(hello.size() - 3);
    peer.send(hello);
    peer.shutdown_send();
    expect_refused(peer, "truncated_frame");
}

TEST_F(ProtocolBadPeer, UnknownMessageType) {
    RawPeer peer(server_->port());
    peer.send(encode_frame(static_cast<MessageType>(99), std::vector<std::uint8_t>{1, 2}));
    expect_refused(peer, "unknown_type");
}

// An older peer (version 1: WEIGHTS records without a position box) and a newer one are both
// refused with a reason naming the two versions; the good client keeps its connection.
TEST_F(ProtocolBadPeer, WrongProtocolVersionGetsAClearError) {
    for (const std::uint16_t version :
         {std::uint16_t(kProtocolVersion - 1), std::uint16_t(kProtocolVersion + 1)}) {
        RawPeer peer(server_->port());
        const std::string json = R"({"client":"other"})";
        peer.send(encode_frame(
            MessageType::Hello,
            std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()), version));
        auto error = peer.read_frame_of(MessageType::Error);
        ASSERT_TRUE(error);
        const auto e = decode_error(*error);
        EXPECT_EQ(e.code, "version_mismatch");
        EXPECT_NE(e.reason.find("version " + std::to_string(version)), std::string::npos)
            << e.reason;
        EXPECT_NE(e.reason.find("version " + std::to_string(kProtocolVersion)), std::string::npos)
            << e.reason;
        EXPECT_TRUE(peer.closed_by_server());
    }
    expect_good_client_unaffected();
}

TEST_F(ProtocolBadPeer, HelloThatIsNotJson) {
    RawPeer peer(server_->port());
    // Bytes that are not UTF-8 end up quoted in the parser's reason; the ERROR must still go out.
    const std::vector<std::uint8_t> junk{'{', '"', 'c', 0xff, 0xfe, 0x80, '"', ':'};
    peer.send(encode_frame(MessageType::Hello, junk));
    expect_refused(peer, "bad_payload");
}

TEST_F(ProtocolBadPeer, FirstFrameNotHello) {
    RawPeer peer(server_->port());
    peer.send(encode_get_weights(0));
    expect_refused(peer, "expected_hello");
}

TEST_F(ProtocolBadPeer, ServerMessageFromAClient) {
    RawPeer peer(server_->port());
    peer.hello();
    peer.send(encode(WeightsMessage{1, {make_weights(1, 1)}}));
    expect_refused(peer, "bad_request");
}

TEST_F(ProtocolBadPeer, SilentPeerHitsTheHandshakeTimeout) {
    RawPeer peer(server_->port());
    const auto before = std::chrono::steady_clock::now();
    expect_refused(peer, "handshake_timeout");
    EXPECT_GE(std::chrono::steady_clock::now() - before, 250ms);
}

TEST_F(ProtocolBadPeer, PeerThatStopsReadingIsDropped) {
    const auto volume = make_volume({181, 217, 181});  // 28 MB: more than socket buffers hold
    server_->set_volume(volume);
    RawPeer peer(server_->port());
    peer.hello();
    peer.send(encode(VolumeRequest{volume_hash(*volume), 0, 0}));
    // The peer reads nothing. The good client keeps its updates meanwhile...
    for (int i = 0; i < 3; ++i) expect_good_client_unaffected();
    // ...and the server gives up on the peer after the write timeout.
    EXPECT_TRUE(poll_until(*good_, [&] { return server_->stats().write_timeouts == 1; }))
        << log_.text();
    // The server thread counts the drop just before it logs it: wait for the line, too.
    EXPECT_TRUE(poll_until(*good_, [&] {
        return log_.text().find("took no data") != std::string::npos;
    })) << log_.text();
    expect_good_client_unaffected();
}

TEST_F(ProtocolBadPeer, PeerThatDisconnectsMidFrame) {
    for (int i = 0; i < 5; ++i) {
        RawPeer peer(server_->port());
        peer.hello();
        auto half = encode(VolumeRequest{1, 2, 3});
        half.resize(half.size() / 2);
        peer.send(half);
        peer.close();
    }
    EXPECT_TRUE(poll_until(*good_, [&] { return server_->stats().clients == 1; })) << log_.text();
    expect_good_client_unaffected();
}

TEST_F(ProtocolBadPeer, MissingOrWrongToken) {
    start("correct horse");
    {
        RawPeer peer(server_->port());
        peer.hello();
        expect_refused(peer, "unauthorized");
    }
    {
        RawPeer peer(server_->port());
        peer.hello("correct horsf");
        expect_refused(peer, "unauthorized");
    }
    RawPeer peer(server_->port());
    peer.hello("correct horse");
    EXPECT_TRUE(peer.read_frame_of(MessageType::Hello));
    // A Client with the wrong token reports why and keeps trying (with back-off).
    Client wrong(fast_client_options(server_->port(), "nope"));
    EXPECT_TRUE(poll_until(
        wrong, [&] { return wrong.last_error().find("unauthorized") != std::string::npos; }));
    EXPECT_EQ(wrong.state(), ClientState::Reconnecting);
}

TEST(ProtocolServerLimits, ClientsOverTheMaximumAreToldTheServerIsFull) {
    LogSink log;
    auto options = fast_server_options(log);
    options.max_clients = 2;
    Server server(options);
    RawPeer a(server.port()), b(server.port());
    a.hello();
    b.hello();
    ASSERT_TRUE(a.read_frame_of(MessageType::Hello));
    ASSERT_TRUE(b.read_frame_of(MessageType::Hello));
    RawPeer c(server.port());
    auto error = c.read_frame_of(MessageType::Error);
    ASSERT_TRUE(error);
    EXPECT_EQ(decode_error(*error).code, "server_full");
}

TEST(ProtocolServerLimits, PublishRejectsWhatTheWireCannotCarry) {
    LogSink log;
    Server server(fast_server_options(log));
    auto bad = make_weights(1, 1);
    bad.w1.pop_back();
    EXPECT_THROW(server.publish({bad}), std::invalid_argument);
    EXPECT_THROW(server.publish({make_weights(1, 1), make_weights(1, 2)}), std::invalid_argument);
    EXPECT_EQ(server.generation(), 0u);
    EXPECT_EQ(server.publish({make_weights(1, 1)}), 1u);
}

}  // namespace
}  // namespace volpaint::protocol
