// Bricks over real sockets on 127.0.0.1, plain and TLS: a renderer's RemoteSource reads every
// level of a three-level uint16 pyramid and gets the server's voxels; a brick corrupted after
// hashing is asked for again; a connection lost mid-stream resumes without a brick sent twice;
// an older peer is refused by name on both sides; requests off the grid, absurd counts and a
// lying server's oversized brick are refused naming the peer.
#include <gtest/gtest.h>

#include <cstring>

#include "binary_run.h"
#include "brick_test_source.h"
#include "common/base/volume_error.h"
#include "common/volume/volume_hash.h"
#include "lying_server.h"
#include "protocol/brick_codec.h"
#include "protocol/brick_messages.h"
#include "protocol/brick_store.h"
#include "protocol/byte_io.h"
#include "protocol/remote_source.h"
#include "protocol/source_description.h"
#include "protocol/tls.h"
#include "protocol_test_support.h"
#include "scratch_dir.h"

namespace volpaint::protocol {
namespace {

using namespace testing;
using volpaint::testing::PyramidTestSource;

constexpr std::uint64_t kSourceId = 0x5eed0000b41c4u;
// 150 x 130 x 70: 3 x 3 x 2 bricks at level 0, cut short at every far edge; 2 x 2 x 1 and 1.
const Dims kDims{150, 130, 70};

std::vector<std::byte> whole_level(const VoxelSource& source, int level) {
    const Dims& d = source.layout().levels[level].dims;
    const VoxelBox box{{0, 0, 0}, {d.x, d.y, d.z}};
    std::vector<std::byte> out(std::size_t(box.count()) * voxel_bytes(source.layout()));
    source.read(level, box, out);
    return out;
}

std::uint64_t bricks_in(const SourceLayout& layout, int only_level = -1) {
    std::uint64_t n = 0;
    for (int k = 0; k < int(layout.levels.size()); ++k)
        if (only_level < 0 || k == only_level) n += BrickGrid(layout.levels[k].dims).brick_count();
    return n;
}

std::shared_ptr<PyramidTestSource> pyramid() {
    return std::make_shared<PyramidTestSource>(kDims, 3);
}

// Every level read through the wire equals the same level read from the server's source.
void expect_levels_equal(const VoxelSource& remote, const VoxelSource& local) {
    ASSERT_EQ(remote.layout().levels.size(), local.layout().levels.size());
    for (int k = 0; k < int(local.layout().levels.size()); ++k)
        EXPECT_TRUE(whole_level(remote, k) == whole_level(local, k)) << "level " << k;
}

void expect_layout_travelled(const SourceLayout& got, const SourceLayout& sent) {
    EXPECT_EQ(got.type, sent.type);
    EXPECT_EQ(got.channels, sent.channels);
    EXPECT_EQ(got.map, sent.map);
    EXPECT_EQ(got.spacing, sent.spacing);
    ASSERT_EQ(got.levels.size(), sent.levels.size());
    for (std::size_t k = 0; k < sent.levels.size(); ++k) {
        EXPECT_EQ(got.levels[k].dims, sent.levels[k].dims) << "level " << k;
        EXPECT_EQ(got.levels[k].factor, sent.levels[k].factor) << "level " << k;
    }
}

// A renderer's store within a budget: past it, each new list drops the held bricks it does not
// name, least recently named first, never a pinned (coarse) level's.
TEST(ProtocolBricks, AStoreOverItsBudgetDropsTheLeastRecentlyNamedFirst) {
    BrickStore store;
    const auto bytes = std::make_shared<const std::vector<std::uint8_t>>(1000, 7);
    const WireBrick a{0, 1}, b{0, 2}, c{0, 3}, coarse{2, 0};
    store.set_budget(2500, 2);
    store.want({a, b, c, coarse});
    for (const WireBrick& w : {a, b, c, coarse}) store.put(w, bytes, 1000);
    EXPECT_EQ(store.stats().held_bytes, 4000u);  // none dropped until a new list comes
    store.want({a});                             // b and c unnamed: dropped; coarse pinned
    EXPECT_NE(store.brick(a), nullptr);
    EXPECT_EQ(store.brick(b), nullptr);
    EXPECT_EQ(store.brick(c), nullptr);
    EXPECT_NE(store.brick(coarse), nullptr);
    EXPECT_EQ(store.stats().evicted, 2u);
    store.want({c});
    store.put(c, bytes, 1000);
    EXPECT_EQ(store.stats().held_bytes, 3000u);
    store.want({c, b});  // a, named longest ago, goes
    EXPECT_EQ(store.brick(a), nullptr);
    EXPECT_NE(store.brick(c), nullptr);
    EXPECT_EQ(store.stats().held_bytes, 2000u);
    ASSERT_EQ(store.outstanding(8).size(), 1u);  // b is asked for again
    EXPECT_EQ(store.outstanding(8).front(), b);
}

TEST(ProtocolBricks, AThreeLevelSourceReadOverTheWireEqualsTheServers) {
    LogSink log;
    auto options = fast_server_options(log);
    options.compress_bricks_on_loopback = true;  // as for a peer on another host
    Server server(options);
    const auto source = pyramid();
    server.set_source(source, kSourceId);
    const auto remote = RemoteSource::open(fast_client_options(server.port()), 3s);
    EXPECT_EQ(remote->description().id, kSourceId);
    EXPECT_EQ(remote->description().brick_edge, kBrickEdge);
    expect_layout_travelled(remote->layout(), source->layout());
    expect_levels_equal(*remote, *source);
    // A box across brick edges, inside level 0.
    const VoxelBox box{{60, 1, 63}, {130, 70, 66}};
    std::vector<std::byte> a(std::size_t(box.count()) * 2), b(a.size());
    remote->read(0, box, a);
    source->read(0, box, b);
    EXPECT_TRUE(a == b);

    const auto stats = remote->stats();
    EXPECT_EQ(stats.bricks_received, bricks_in(source->layout()));  // each once
    EXPECT_EQ(stats.duplicates, 0u);
    EXPECT_EQ(stats.hash_failures, 0u);
    EXPECT_EQ(stats.voxel_bytes,
              std::uint64_t(kDims.count()) * 2 + 75 * 65 * 35 * 2 + 38 * 33 * 18 * 2);
    // Smooth voxels with 4 bits of noise shrink under DEFLATE: fewer bytes came than voxels.
    EXPECT_LT(stats.bytes_received, stats.voxel_bytes);
    EXPECT_EQ(server.stats().bricks_sent, stats.bricks_received);
}

TEST(ProtocolBricks, OverTlsTheSameBricksCome) {
    LogSink log;
    const auto dir = volpaint::testing::scratch_dir();
    auto options = fast_server_options(log);
    options.tls = load_or_create_tls_identity(dir / "tls");
    Server server(options);
    const auto source = pyramid();
    server.set_source(source, kSourceId);
    auto client = fast_client_options(server.port());
    client.tls.enabled = true;
    client.tls.fingerprint = server.tls_fingerprint();
    const auto remote = RemoteSource::open(client, 3s);
    expect_levels_equal(*remote, *source);
    EXPECT_EQ(remote->stats().bricks_received, bricks_in(source->layout()));
}

// On loopback (the default) bricks go raw: bytes cost less there than deflating them.
TEST(ProtocolBricks, OnLoopbackBricksAreTheStoredVoxelsAsTheyAre) {
    LogSink log;
    Server server(fast_server_options(log));
    const auto source = pyramid();
    server.set_source(source, kSourceId);
    const auto remote = RemoteSource::open(fast_client_options(server.port()), 3s);
    expect_levels_equal(*remote, *source);
    const auto stats = remote->stats();
    EXPECT_EQ(stats.bytes_received, stats.voxel_bytes + stats.bricks_received * kBrickFieldsBytes);
}

TEST(ProtocolBricks, TheTrainersVolumeIsServedAsOneFloatLevel) {
    LogSink log;
    Server server(fast_server_options(log));
    auto volume = std::make_shared<Volume>(Dims{70, 20, 9}, 1);
    for (std::size_t i = 0; i < volume->floats().size(); ++i) volume->floats()[i] = float(i) * 0.5f;
    server.set_volume(volume);
    const auto remote = RemoteSource::open(fast_client_options(server.port()), 3s);
    EXPECT_EQ(remote->description().id, volume_hash(*volume));  // the whole fetch's hash
    EXPECT_EQ(remote->layout().type, DataType::Float32);
    ASSERT_EQ(remote->layout().levels.size(), 1u);
    const auto bytes = whole_level(*remote, 0);
    ASSERT_EQ(bytes.size(), volume->floats().size() * sizeof(float));
    EXPECT_EQ(std::memcmp(bytes.data(), volume->floats().data(), bytes.size()), 0);
}

TEST(ProtocolBricks, ABrickCorruptedAfterHashingIsAskedForAgainAndTheFailureLogged) {
    LogSink log, client_log;
    auto options = fast_server_options(log);
    options.hooks.corrupt_bricks = 1;
    Server server(options);
    const auto source = pyramid();
    server.set_source(source, kSourceId);
    auto client = fast_client_options(server.port());
    client.log = client_log.callback();
    const auto remote = RemoteSource::open(client, 3s);
    EXPECT_TRUE(whole_level(*remote, 0) == whole_level(*source, 0));
    const auto stats = remote->stats();
    EXPECT_EQ(stats.hash_failures, 1u);
    EXPECT_EQ(stats.bricks_received, bricks_in(source->layout(), 0));
    EXPECT_EQ(server.stats().bricks_sent, stats.bricks_received + 1);  // the one, once more
    const std::string text = client_log.text();
    EXPECT_NE(text.find("server 127.0.0.1:" + std::to_string(server.port())), std::string::npos)
        << text;
    EXPECT_NE(text.find("failed its hash check"), std::string::npos) << text;
    EXPECT_NE(text.find("asking for it again"), std::string::npos) << text;
}

// The frame loop's way: request() each frame, brick() when it came; nothing waits.
TEST(ProtocolBricks, AConnectionLostMidStreamResumesWithoutABrickSentTwice) {
    LogSink log;
    auto options = fast_server_options(log);
    constexpr int kBeforeDrop = 5;
    options.hooks.drop_after_bricks = kBeforeDrop;
    Server server(options);
    const auto source = pyramid();
    server.set_source(source, kSourceId);
    const auto remote = RemoteSource::open(fast_client_options(server.port()), 3s);
    const BrickGrid grid = remote->grid(0);
    std::vector<BrickKey> wanted;
    for (std::int64_t i = 0; i < grid.brick_count(); ++i) wanted.push_back({0, grid.unlinear(i)});
    const auto all_held = [&] {
        return std::all_of(wanted.begin(), wanted.end(),
                           [&](const BrickKey& k) { return remote->brick(k) != nullptr; });
    };
    EXPECT_TRUE(wait_until(
        [&] {
            remote->request(wanted);  // as every frame would: the same list costs nothing
            return all_held();
        },
        5s))
        << log.text() << remote->connection_error();
    const auto stats = remote->stats();
    EXPECT_EQ(stats.connections, 2u) << remote->connection_error();
    EXPECT_NE(remote->connection_error().find("closed by the server"), std::string::npos)
        << remote->connection_error();
    EXPECT_EQ(stats.duplicates, 0u);
    EXPECT_EQ(stats.bricks_received, std::uint64_t(grid.brick_count()));
    // Five on the first connection, the rest on the second: none twice.
    EXPECT_EQ(server.stats().bricks_sent, std::uint64_t(grid.brick_count()));
    for (const auto& k : wanted) {
        const VoxelBox box = grid.box(k.index);
        std::vector<std::byte> expected(std::size_t(box.count()) * 2);
        source->read(0, box, expected);
        const auto got = remote->brick(k);
        ASSERT_EQ(got->size(), expected.size());
        EXPECT_EQ(std::memcmp(got->data(), expected.data(), expected.size()), 0);
    }
}

TEST(ProtocolBricks, AnOlderRendererIsRefusedByNameWithBothVersions) {
    LogSink log;
    Server server(fast_server_options(log));
    RawPeer old(server.port());
    const std::string json = R"({"client":"old-renderer"})";
    old.send(encode_frame(
        MessageType::Hello,
        std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()), 2));
    const auto f = old.read_frame_of(MessageType::Error);
    ASSERT_TRUE(f);
    const auto e = decode_error(*f);
    EXPECT_EQ(e.code, "version_mismatch");
    EXPECT_NE(e.reason.find("version 2"), std::string::npos) << e.reason;
    EXPECT_NE(e.reason.find("version 3"), std::string::npos) << e.reason;
    EXPECT_TRUE(old.closed_by_server());
    EXPECT_TRUE(
        wait_until([&] { return log.text().find("version_mismatch") != std::string::npos; }));
    EXPECT_NE(log.text().find("refusing 127.0.0.1:"), std::string::npos) << log.text();
}

TEST(ProtocolBricks, AnOlderTrainerIsRefusedByNameWithBothVersions) {
    const std::string json = R"({"server":"old-trainer","protocol":2,"token_required":false})";
    LyingServer old({encode_frame(
        MessageType::Hello,
        std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()), 2)});
    Client client(fast_client_options(old.port()));
    ASSERT_TRUE(poll_until(client, [&] { return client.counters().disconnects > 0; }));
    const std::string error = client.last_error();
    EXPECT_NE(error.find("server 127.0.0.1:" + std::to_string(old.port())), std::string::npos)
        << error;
    EXPECT_NE(error.find("version_mismatch"), std::string::npos) << error;
    EXPECT_NE(error.find("version 2"), std::string::npos) << error;
    EXPECT_NE(error.find("speaks 3"), std::string::npos) << error;
    EXPECT_EQ(client.counters().connects, 0u);
    // A RemoteSource says the same when it gives up.
    try {
        RemoteSource::open(fast_client_options(old.port()), 500ms);
        ADD_FAILURE() << "an old trainer gave a source";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("version_mismatch"), std::string::npos) << e.what();
    }
}

// A raw peer past HELLO that has read the server's SOURCE.
struct BrickPeer {
    explicit BrickPeer(std::uint16_t port) : peer(port) {
        peer.hello({}, "raw-brick-peer");
        const auto f = peer.read_frame_of(MessageType::Source);
        if (f) source = decode_source(*f);
    }
    ErrorMessage answer(const BrickRequest& request) {
        peer.send(encode(request));
        const auto f = peer.read_frame_of(MessageType::Error);
        return f ? decode_error(*f) : ErrorMessage{"none", "no ERROR came", false};
    }
    RawPeer peer;
    SourceDescription source;
};

TEST(ProtocolBricks, RequestsOffTheGridOrOfAbsurdCountsAreRefusedNamingThePeer) {
    LogSink log;
    Server server(fast_server_options(log));
    server.set_source(pyramid(), kSourceId);
    Client good(fast_client_options(server.port()));
    ASSERT_TRUE(poll_until(good, [&] { return good.source() != nullptr; }));
    EXPECT_EQ(good.source()->id, kSourceId);
    {
        BrickPeer p(server.port());
        ASSERT_EQ(p.source.id, kSourceId);
        const auto e = p.answer({kSourceId, {{{3, 0}, false}}});
        EXPECT_EQ(e.code, "bad_request");
        EXPECT_NE(e.reason.find("level 3, the source has 3"), std::string::npos) << e.reason;
        EXPECT_TRUE(e.fatal);
    }
    {
        BrickPeer p(server.port());
        const auto e = p.answer({kSourceId, {{{0, 1}, false}, {{1, 4}, false}}});
        EXPECT_EQ(e.code, "bad_request");
        EXPECT_NE(e.reason.find("brick 4 of level 1, which has 4 bricks"), std::string::npos)
            << e.reason;
    }
    {
        BrickPeer p(server.port());
        ByteWriter w;  // a count far past the limit, in a payload that does not hold it
        w.put(kSourceId);
        w.put(std::uint32_t(1) << 30);
        p.peer.send(encode_frame(MessageType::BrickRequest, w.bytes()));
        const auto f = p.peer.read_frame_of(MessageType::Error);
        ASSERT_TRUE(f);
        const auto e = decode_error(*f);
        EXPECT_EQ(e.code, "bad_request");
        EXPECT_NE(e.reason.find("at most 4096"), std::string::npos) << e.reason;
    }
    {
        BrickPeer p(server.port());
        const auto e = p.answer({kSourceId + 1, {{{0, 0}, false}}});
        EXPECT_EQ(e.code, "volume_unavailable");  // another source: said, not fatal
        EXPECT_FALSE(e.fatal);
        EXPECT_NE(e.reason.find(format_volume_hash(kSourceId)), std::string::npos) << e.reason;
    }
    EXPECT_TRUE(wait_until([&] {
        return log.text().find("raw-brick-peer") != std::string::npos &&
               log.text().find("bad_request") != std::string::npos;
    })) << log.text();
    EXPECT_NE(log.text().find("refusing 127.0.0.1:"), std::string::npos) << log.text();
    // The good client was never disturbed.
    good.poll();
    EXPECT_EQ(good.counters().disconnects, 0u) << good.last_error();
}

// A source whose level 1 cannot be read (as a damaged file's region would not be).
class HalfReadableSource final : public VoxelSource {
  public:
    const SourceLayout& layout() const override { return inner_.layout(); }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override {
        if (level == 1) throw VolumeError(name(), "bytes 4096..8191: input/output error");
        inner_.read(level, box, out);
    }
    std::string name() const override { return "damaged.nii"; }

  private:
    PyramidTestSource inner_{kDims, 3};
};

TEST(ProtocolBricks, ABrickTheServerCannotReadIsAnErrorNamingServerAndFileNotAnEnd) {
    LogSink log;
    Server server(fast_server_options(log));
    server.set_source(std::make_shared<HalfReadableSource>(), kSourceId);
    const auto remote = RemoteSource::open(fast_client_options(server.port()), 3s);
    std::vector<std::byte> out(2);
    try {
        remote->read(1, {{0, 0, 0}, {1, 1, 1}}, out);
        ADD_FAILURE() << "an unreadable brick was read";
    } catch (const VolumeError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("server 127.0.0.1:" + std::to_string(server.port())), std::string::npos)
            << what;
        EXPECT_NE(what.find("damaged.nii: bytes 4096..8191: input/output error"), std::string::npos)
            << what;
    }
    // The connection stays: level 0 still comes.
    EXPECT_NO_THROW(whole_level(*remote, 0));
    EXPECT_EQ(remote->stats().connections, 1u);
    EXPECT_NE(log.text().find("cannot read brick 0 of level 1"), std::string::npos) << log.text();
}

TEST(ProtocolBricks, ASourceReplacedOnTheServerEndsTheOldOnesReadsByName) {
    LogSink log;
    Server server(fast_server_options(log));
    server.set_source(pyramid(), kSourceId);
    const auto remote = RemoteSource::open(fast_client_options(server.port()), 3s);
    EXPECT_NO_THROW(whole_level(*remote, 2));
    server.set_source(pyramid(), kSourceId + 1);  // another volume opened in the trainer
    std::vector<std::byte> out(2);
    EXPECT_TRUE(wait_until([&] {
        try {
            remote->read(0, {{0, 0, 0}, {1, 1, 1}}, out);
            return false;
        } catch (const VolumeError& e) {
            return std::string(e.what()).find("now serves source " +
                                              format_volume_hash(kSourceId + 1)) !=
                   std::string::npos;
        }
    }));
}

TEST(ProtocolBricks, TheProbeReadsTheCoarsestLevelBrickByBrick) {
    LogSink log;
    Server server(fast_server_options(log));
    server.set_scene(make_scene(1));
    server.publish({make_weights(1, 1)});
    server.set_source(pyramid(), kSourceId);
    const auto run = volpaint::testing::run_binary(
        "volpaint-probe",
        "127.0.0.1:" + std::to_string(server.port()) + " --fetch-coarsest --timeout 5");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("\"bricks\": 1,"), std::string::npos) << run.output;  // 38x33x18
    EXPECT_NE(run.output.find("\"voxel_bytes\": " + std::to_string(38 * 33 * 18 * 2)),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find(format_volume_hash(kSourceId)), std::string::npos) << run.output;
}

SourceDescription lying_description() {
    SourceDescription d;
    d.id = kSourceId;
    d.layout = pyramid()->layout();
    return d;
}

TEST(ProtocolBricks, ABrickLargerThanItsBoxIsRefusedNamingTheServer) {
    const SourceDescription d = lying_description();
    const std::vector<std::uint8_t> too_many(64 * 64 * 64 * 2 + 2, 7);  // one voxel more
    BrickMessage lie{kSourceId, {0, 0},  BrickEncoding::Raw, std::uint32_t(too_many.size()),
                     0,         too_many};
    LyingServer liar(LyingServer::after_welcome({encode(d)}),
                     {{MessageType::BrickRequest, {encode(lie)}}});
    auto options = fast_client_options(liar.port());
    auto remote = RemoteSource::open(options, 3s, 1s);
    std::vector<std::byte> out(4 * 2);
    try {
        remote->read(0, {{0, 0, 0}, {4, 1, 1}}, out);
        ADD_FAILURE() << "a brick larger than its box was taken";
    } catch (const VolumeError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("server 127.0.0.1:" + std::to_string(liar.port())), std::string::npos)
            << what;
        EXPECT_NE(what.find("brick 0 of level 0 says 524290 bytes, its box holds 524288"),
                  std::string::npos)
            << what;
    }
    EXPECT_EQ(remote->stats().bricks_received, 0u);
}

TEST(ProtocolBricks, ADeflateBombIsRefusedBeforeItGrowsPastItsBox) {
    const SourceDescription d = lying_description();
    // A valid DEFLATE stream of 4 MiB of zeros, under a header claiming the box's size.
    std::vector<std::uint8_t> zeros(4u << 20, 0);
    BrickEncoder encoder(6);
    const auto bomb = encoder.deflate(zeros);
    ASSERT_TRUE(bomb);
    BrickMessage lie{kSourceId, {0, 0}, BrickEncoding::Deflate, 64 * 64 * 64 * 2, 0, *bomb};
    LyingServer liar(LyingServer::after_welcome({encode(d)}),
                     {{MessageType::BrickRequest, {encode(lie)}}});
    auto remote = RemoteSource::open(fast_client_options(liar.port()), 3s, 1s);
    std::vector<std::byte> out(2);
    EXPECT_THROW(remote->read(0, {{0, 0, 0}, {1, 1, 1}}, out), VolumeError);
    EXPECT_NE(remote->connection_error().find("inflates to more than 524288"), std::string::npos)
        << remote->connection_error();
}

TEST(ProtocolBricks, SourceLayoutsNoRendererCouldTakeAreRefusedByName) {
    SourceDescription d = lying_description();
    d.layout.type = DataType::Float64;
    EXPECT_THROW(encode(d), ProtocolError);
    d = lying_description();
    d.brick_edge = 1024;
    EXPECT_THROW(encode(d), ProtocolError);
    // Hand-made JSON: 17 levels, a level of 0 voxels.
    const auto refuse = [](const std::string& json, const std::string& why) {
        Frame f{kProtocolVersion, MessageType::Source, {json.begin(), json.end()}};
        try {
            decode_source(f);
            ADD_FAILURE() << json;
        } catch (const ProtocolError& e) {
            EXPECT_EQ(e.code(), ErrorCode::BadPayload);
            EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
        }
    };
    const std::string head =
        R"({"id":"xxh64:0000000000000001","type":"uint16","channels":1,"spacing":[1,1,1],)"
        R"("map":{"slope":0,"inter":0},"brick_edge":64,"levels":)";
    std::string many = "[";
    for (int i = 0; i < 17; ++i)
        many += std::string(i ? "," : "") + R"({"dims":[1,1,1],"factor":[1,1,1]})";
    refuse(head + many + "]}", "17 levels, at most 16");
    refuse(head + R"([{"dims":[0,5,5],"factor":[1,1,1]}]})", "level dims 0");
    refuse(head + R"([{"dims":[5,5,5],"factor":[2,1,1]}]})", "level 0 has factor 2");
}

}  // namespace
}  // namespace volpaint::protocol
