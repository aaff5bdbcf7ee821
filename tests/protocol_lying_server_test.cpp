// The client against a trainer that lies (tests/lying_server.h, real sockets on 127.0.0.1): each
// lie ends in a clear error naming the server, no crash, and little time and memory.
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "common/paint/paint_limits.h"
#include "lying_server.h"

#include "protocol/log_text.h"
#include "protocol_test_support.h"
#include "renderer/trainer_weight_source.h"

namespace volpaint::protocol {
namespace {

using namespace testing;
using Clock = std::chrono::steady_clock;

std::vector<std::uint8_t> scene_frame(const std::string& json) {
    return encode_frame(MessageType::Scene,
                        std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()));
}

// A valid scene's JSON with the volume's dims replaced by `dims` (JSON text).
std::string scene_json_with_dims(const std::string& dims) {
    std::string json = nlohmann::json(make_scene(1)).dump();
    const auto at = json.find("\"dims\":[0,0,0]");
    return json.replace(at, 14, "\"dims\":" + dims);
}

std::string decode_error_of(const std::vector<std::uint8_t>& frame) {
    FrameDecoder decoder;
    decoder.feed(frame);
    try {
        decode_scene(*decoder.next());
    } catch (const ProtocolError& e) {
        return e.what();
    }
    return "(no error)";
}

ClientOptions lying_client_options(const LyingServer& server) {
    return fast_client_options(server.port());
}

bool error_says(const Client& client, const std::string& what) {
    return client.last_error().find(what) != std::string::npos;
}

// WEIGHTS for 7 inputs when the scene's spec has 11: dropped, the good ones kept.
TEST(ProtocolLyingServer, WeightsForAnotherInputCountAreDroppedAndTheGoodOnesKept) {
    LyingServer server(LyingServer::after_welcome(
        {encode(make_scene(1)), encode(WeightsMessage{1, {make_weights(1, 1)}}),
         encode(WeightsMessage{2, {make_weights(1, 2, /*inputs=*/7)}})}));
    Client client(lying_client_options(server));
    ASSERT_TRUE(poll_until(client, [&] { return error_says(client, "WEIGHTS for 7 inputs"); }))
        << client.last_error();
    const std::string& e = client.last_error();
    EXPECT_NE(e.find("127.0.0.1:" + std::to_string(server.port())), std::string::npos) << e;
    EXPECT_NE(e.find("the scene's spec has 11"), std::string::npos) << e;
    EXPECT_NE(e.find("keeping the last good weights"), std::string::npos) << e;
    EXPECT_EQ(client.weights_generation(), 1u);
    ASSERT_EQ(client.weights().size(), 1u);
    EXPECT_EQ(client.weights()[0].inputs, 11);
    EXPECT_GE(client.counters().disconnects, 1u);
}

// A scene this renderer must refuse: more materials to bake than it bakes.
Scene scene_over_the_baked_limit() {
    Scene scene = make_scene(1);
    scene.materials.clear();
    // As many materials as a scene may hold, all frozen: one more to bake than a renderer can.
    for (std::uint32_t id = 1; id <= kMaxMaterials; ++id)
        scene.materials.push_back({id, {std::to_string(id), {1, 1, 1}, 0.3f, {}}, true, 8});
    return scene;
}

// 40 frozen materials for a renderer that bakes 8: refused on arrival, nothing built.
TEST(ProtocolLyingServer, SceneOverTheBakedLimitIsRefusedOnArrival) {
    LyingServer server(LyingServer::after_welcome({encode(scene_over_the_baked_limit())}));
    ClientOptions o = lying_client_options(server);
    o.limits.max_baked = 8;
    Client client(o);
    const auto start = Clock::now();
    ASSERT_TRUE(poll_until(client, [&] { return error_says(client, "9 materials to bake"); }))
        << client.last_error();
    EXPECT_LT(Clock::now() - start, 1s);
    EXPECT_TRUE(error_says(client, "at most 8")) << client.last_error();
    EXPECT_FALSE(client.scene().has_value());
}

// A scene's dims must be exact integers; material ids must differ.
TEST(ProtocolLyingServer, SceneDimsMustBeWholeNumbersAndIdsUnique) {
    EXPECT_NE(decode_error_of(scene_frame(scene_json_with_dims("[1.5,4,4]")))
                  .find("dimension 1.5 is not a whole number"),
              std::string::npos);
    const std::string huge = decode_error_of(scene_frame(scene_json_with_dims("[1e300,4,4]")));
    EXPECT_NE(huge.find("1e+300"), std::string::npos) << huge;
    EXPECT_NE(
        decode_error_of(scene_frame(scene_json_with_dims("[70000,4,4]"))).find("out of range"),
        std::string::npos);
    EXPECT_EQ(decode_error_of(scene_frame(scene_json_with_dims("[4,4,4]"))), "(no error)");
    Scene twice = make_scene(1);
    twice.materials.push_back(twice.materials[0]);
    EXPECT_NE(decode_error_of(encode(twice)).find("material id 1 appears twice"),
              std::string::npos);
}

TEST(ProtocolLyingServer, DuplicateMaterialIdsOverTheWireAreNamed) {
    Scene twice = make_scene(1);
    twice.materials.push_back(twice.materials[0]);
    LyingServer server(LyingServer::after_welcome({encode(twice)}));
    Client client(lying_client_options(server));
    ASSERT_TRUE(poll_until(client, [&] { return error_says(client, "appears twice"); }))
        << client.last_error();
    EXPECT_FALSE(client.scene().has_value());
}

// The volume's bytes do not hash to what the scene promised: the client says so and
// does not start the fetch over (which would hide the reason).
TEST(ProtocolLyingServer, VolumeWithTheWrongHashIsNamed) {
    auto volume = std::make_shared<Volume>(Dims{8, 8, 8}, 1, Spacing{1, 1, 1});
    for (std::size_t i = 0; i < volume->floats().size(); ++i) volume->floats()[i] = float(i % 7);
    VolumeIdentity claimed = identify_volume(*volume);
    claimed.hash ^= 0x10;
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(volume->floats().data());
    const VolumeChunk chunk{claimed.hash, 0, claimed.voxel_bytes(),
                            std::span(bytes, claimed.voxel_bytes())};
    LyingServer server(LyingServer::after_welcome({encode(make_scene(1, claimed))}),
                       {{MessageType::VolumeRequest, {encode(chunk)}}});
    Client client(lying_client_options(server));
    ASSERT_TRUE(poll_until(client, [&] { return client.scene().has_value(); }));
    client.fetch_volume();
    ASSERT_TRUE(poll_until(client, [&] { return error_says(client, "hash mismatch"); }))
        << client.last_error();
    for (int i = 0; i < 10; ++i) client.fetch_volume();  // a renderer asks every frame
    EXPECT_EQ(client.volume_progress().state, FetchState::Failed);
    EXPECT_NE(client.volume_progress().error.find("hash mismatch"), std::string::npos);
    EXPECT_EQ(client.fetched_volume(), nullptr);
}

// A volume over the memory limit is refused before anything is allocated.
TEST(ProtocolLyingServer, VolumeOverTheMemoryLimitIsNeverAllocated) {
    for (const std::int64_t n : {1024, 65536}) {
        VolumeIdentity huge;
        huge.dims = {n, n, n};
        huge.hash = 0x1234;
        LyingServer server(LyingServer::after_welcome({encode(make_scene(1, huge))}));
        ClientOptions o = lying_client_options(server);
        o.limits.max_volume_bytes = 1u << 30;
        Client client(o);
        ASSERT_TRUE(poll_until(client, [&] { return client.scene().has_value(); }));
        const auto start = Clock::now();
        client.fetch_volume();
        EXPECT_LT(Clock::now() - start, 100ms);
        EXPECT_EQ(client.volume_progress().state, FetchState::Failed);
        EXPECT_TRUE(error_says(client, "more than the limit of 1073741824")) << client.last_error();
        EXPECT_TRUE(error_says(client, std::to_string(std::uint64_t(n) * n * n * 4)));
    }
}

// 16 MiB of "[" costs a size check, not a parse; deep nesting is refused unparsed.
TEST(ProtocolLyingServer, HostileSceneJsonCostsLittle) {
    LyingServer big(LyingServer::after_welcome({scene_frame(std::string(16u << 20, '['))}));
    Client client(lying_client_options(big));
    auto start = Clock::now();
    ASSERT_TRUE(poll_until(client, [&] { return error_says(client, "exceeds the maximum"); }))
        << client.last_error();
    EXPECT_LT(Clock::now() - start, 2s);

    LyingServer deep(LyingServer::after_welcome({scene_frame(std::string(100000, '['))}));
    Client deep_client(lying_client_options(deep));
    start = Clock::now();
    ASSERT_TRUE(poll_until(deep_client, [&] { return error_says(deep_client, "deeper than 32"); }))
        << deep_client.last_error();
    EXPECT_LT(Clock::now() - start, 1s);
    // Brackets inside strings are text, not nesting.
    Scene named = make_scene(1);
    named.materials[0].style.name = std::string(1000, '[');
    FrameDecoder decoder;
    decoder.feed(encode(named));
    EXPECT_EQ(decode_scene(*decoder.next()).materials[0].style.name, named.materials[0].style.name);
}

// A peer's text reaches the terminal escaped and cut to a line.
TEST(ProtocolLyingServer, PeerTextIsEscapedAndCapped) {
    EXPECT_EQ(log_safe("ok \x1b[2J\n\\ caf\xc3\xa9"), "ok \\x1b[2J\\x0a\\\\ caf\\xc3\\xa9");
    const std::string flood(8u << 20, 'A');
    const std::string cut = log_safe(flood, 10);
    EXPECT_EQ(cut, "AAAAAAAAAA... (8388608 bytes)");

    LyingServer server(
        LyingServer::after_welcome({encode(ErrorMessage{"bad_payload", "\x1b[2J" + flood, true})}));
    Client client(lying_client_options(server));
    ASSERT_TRUE(poll_until(client, [&] { return error_says(client, "(8388612 bytes)"); }))
        << client.last_error().substr(0, 200);
    EXPECT_LT(client.last_error().size(), 400u);
    EXPECT_TRUE(error_says(client, "\\x1b[2J"));
    EXPECT_EQ(client.last_error().find('\x1b'), std::string::npos);
}

// A trainer that accepts the renderer and then sends a scene it must refuse, every time: the
// renderer retries ever more slowly (100 ms doubling, a good connection would reset it) and its
// log says the reason once and that it keeps retrying once, not a line per reconnect.
TEST(ProtocolLyingServer, ARefusedSceneIsRetriedWithBackOffAndLoggedOnce) {
    LyingServer server(LyingServer::after_welcome({encode(scene_over_the_baked_limit())}));
    ClientOptions o;  // the renderer's own back-off, not the tests' fast one
    o.server = {"127.0.0.1", server.port()};
    TrainerWeightSource source(o, nullptr);
    std::vector<std::string> lines;
    const auto start = Clock::now();
    // A window of 4 s, longer where a loaded machine has not yet tried three times.
    while ((Clock::now() - start < 4s || server.connections() < 3) && Clock::now() - start < 30s) {
        source.poll();
        if (std::string line = source.take_event(); !line.empty()) lines.push_back(line);
        std::this_thread::sleep_for(5ms);
    }
    std::string all;
    for (const auto& l : lines) all += l + "\n";
    // Retries after 100, 200, 400, 800, 1600 ms (+-20 %): at most 6 connections in 4 s, fewer
    // on a slow machine, never more. Reset at every HELLO, it was about 32.
    EXPECT_GE(server.connections(), 3);
    EXPECT_LE(server.connections(), 7);
    // The reason, then that it keeps retrying (a third only if a loaded machine timed one out).
    ASSERT_GE(lines.size(), 2u) << all;
    EXPECT_LE(lines.size(), 3u) << all;
    EXPECT_NE(lines[0].find("SCENE has " + std::to_string(kMaxMaterials) + " materials to bake"),
              std::string::npos)
        << all;
    EXPECT_NE(lines[0].find("127.0.0.1:" + std::to_string(server.port())), std::string::npos);
    EXPECT_NE(all.find("retrying with back-off"), std::string::npos) << all;
}

// Nothing counts before the server has answered HELLO: a SCENE or WEIGHTS ahead of it is
// refused, naming the server and what came.
TEST(ProtocolLyingServer, SceneOrWeightsBeforeHelloAreRefusedByName) {
    LyingServer scene_first({encode(make_scene(1))});
    Client a(lying_client_options(scene_first));
    ASSERT_TRUE(poll_until(a, [&] { return error_says(a, "before the server answered HELLO"); }))
        << a.last_error();
    EXPECT_TRUE(error_says(a, "SCENE before")) << a.last_error();
    EXPECT_TRUE(error_says(a, "127.0.0.1:" + std::to_string(scene_first.port())));
    EXPECT_FALSE(a.scene().has_value());

    LyingServer weights_first({encode(WeightsMessage{1, {make_weights(1, 1)}})});
    Client b(lying_client_options(weights_first));
    ASSERT_TRUE(poll_until(b, [&] { return error_says(b, "before the server answered HELLO"); }))
        << b.last_error();
    EXPECT_TRUE(error_says(b, "WEIGHTS before")) << b.last_error();
    EXPECT_TRUE(b.weights().empty());
    EXPECT_EQ(b.counters().weight_updates, 0u);
}

// Two weight sets for one material: which one would the renderer draw? Refused by name.
TEST(ProtocolLyingServer, DuplicateWeightSetIdsAreRefusedByName) {
    LyingServer server(LyingServer::after_welcome(
        {encode(make_scene(1)),
         encode(WeightsMessage{1, {make_weights(1, 1), make_weights(1, 2)}})}));
    Client client(lying_client_options(server));
    ASSERT_TRUE(poll_until(client, [&] { return error_says(client, "material 1 twice"); }))
        << client.last_error();
    EXPECT_TRUE(error_says(client, "127.0.0.1:" + std::to_string(server.port())));
    EXPECT_TRUE(client.weights().empty());
    EXPECT_EQ(client.weights_generation(), 0u);
}

}  // namespace
}  // namespace volpaint::protocol
