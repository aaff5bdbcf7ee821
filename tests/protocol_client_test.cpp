// The client in a renderer's shoes, on 127.0.0.1: many clients, server restarts, servers that
// die mid-frame or go quiet, scene changes apart from weight updates, and volume fetches.
#include <gtest/gtest.h>

#include "common/volume/volume_hash.h"
#include "protocol_test_support.h"
#include "tests/volume_values.h"

namespace volpaint::protocol {
namespace {

using namespace testing;

std::shared_ptr<Volume> make_volume(Dims dims, float seed) {
    auto v = std::make_shared<Volume>(dims, 1, Spacing{1, 1, 1.5f});
    for (std::size_t i = 0; i < v->floats().size(); ++i)
        v->floats()[i] = float((i * 2654435761u) % 65521) * 0.01f + seed;
    return v;
}

// What the client reports changed once it holds `scene` from the server (nothing on a timeout).
std::optional<SceneChange> change_after(Server& server, Client& client, Scene scene) {
    const std::uint64_t version = scene.version;
    server.set_scene(std::move(scene));
    EXPECT_TRUE(poll_until(client, [&] { return client.scene()->version == version; }));
    return client.take_scene_change();
}

TEST(ProtocolClient, ManyClientsSeeIncreasingVersionsAndEndOnTheNewest) {
    LogSink log;
    Server server(fast_server_options(log));
    server.set_scene(make_scene(1));
    constexpr int kClients = 256;
    std::vector<std::unique_ptr<Client>> clients;
    std::vector<Client*> all;
    for (int i = 0; i < kClients; ++i) {
        clients.push_back(std::make_unique<Client>(fast_client_options(server.port())));
        all.push_back(clients.back().get());
    }
    ASSERT_TRUE(poll_until(
        all,
        [&] {
            return std::all_of(all.begin(), all.end(),
                               [](Client* c) { return c->state() == ClientState::Connected; });
        },
        10s))
        << log.text();

    std::vector<std::vector<std::uint64_t>> seen(kClients);
    const auto record = [&] {
        for (int i = 0; i < kClients; ++i) {
            all[i]->poll();
            if (!all[i]->take_weights_changed()) continue;
            const auto& w = all[i]->weights();
            ASSERT_EQ(w.size(), 1u);
            // The payload belongs to the generation it came with.
            EXPECT_EQ(w[0].version, all[i]->weights_generation());
            seen[i].push_back(all[i]->weights_generation());
        }
    };
    constexpr std::uint64_t kVersions = 40;
    for (std::uint64_t v = 1; v <= kVersions; ++v) {
        ASSERT_EQ(server.publish({make_weights(1, v)}), v);
        const auto until = std::chrono::steady_clock::now() + 3ms;
        while (std::chrono::steady_clock::now() < until) record();
    }
    const auto until = std::chrono::steady_clock::now() + 5s;
    while (std::chrono::steady_clock::now() < until &&
           !std::all_of(all.begin(), all.end(),
                        [&](Client* c) { return c->weights_generation() == kVersions; }))
        record();
    std::size_t updates = 0;
    for (int i = 0; i < kClients; ++i) {
        ASSERT_FALSE(seen[i].empty()) << "client " << i;
        EXPECT_TRUE(std::is_sorted(seen[i].begin(), seen[i].end(), std::less_equal<>()) &&
                    std::adjacent_find(seen[i].begin(), seen[i].end()) == seen[i].end())
            << "client " << i << " saw versions out of order";
        EXPECT_EQ(seen[i].back(), kVersions) << "client " << i;
        EXPECT_EQ(all[i]->counters().disconnects, 0u) << all[i]->last_error();
        updates += seen[i].size();
    }
    std::printf("%d clients, %llu versions: %zu updates seen (newest wins: some skipped)\n",
                kClients, static_cast<unsigned long long>(kVersions), updates);
}

TEST(ProtocolClient, SceneChangesAreReportedApartFromWeightUpdates) {
    LogSink log;
    Server server(fast_server_options(log));
    Client client(fast_client_options(server.port()));
    server.set_scene(make_scene(1));
    ASSERT_TRUE(poll_until(client, [&] { return client.scene().has_value(); }));
    auto first = client.take_scene_change();
    ASSERT_TRUE(first);
    EXPECT_TRUE(first->volume && first->spec && first->materials);
    EXPECT_FALSE(client.take_weights_changed());

    server.publish({make_weights(1, 1)});
    ASSERT_TRUE(poll_until(client, [&] { return client.weights_generation() == 1; }));
    EXPECT_TRUE(client.take_weights_changed());
    EXPECT_FALSE(client.take_weights_changed());  // once per update
    EXPECT_FALSE(client.take_scene_change());
    ASSERT_NE(client.weights_for(1), nullptr);
    EXPECT_EQ(client.weights_for(2), nullptr);

    Scene more = make_scene(2);
    more.materials.push_back({2, {"skull", {1, 1, 1}, 0.8f, {}}, true, 8});
    const auto added = change_after(server, client, more);
    ASSERT_TRUE(added);
    EXPECT_TRUE(added->materials);
    EXPECT_FALSE(added->spec || added->volume);

    Scene spec = more;
    spec.version = 3;
    spec.spec.neighbours = 0;
    const auto respec = change_after(server, client, spec);
    ASSERT_TRUE(respec);
    EXPECT_TRUE(respec->spec);
    EXPECT_FALSE(respec->materials || respec->volume);
    EXPECT_FALSE(client.take_weights_changed());
    EXPECT_EQ(client.counters().scene_changes, 3u);
    EXPECT_EQ(client.counters().weight_updates, 1u);
}

TEST(ProtocolClient, ServerRestartedWhileClientsPoll) {
    LogSink log;
    auto server = std::make_unique<Server>(fast_server_options(log));
    const std::uint16_t port = server->port();
    server->set_scene(make_scene(1));
    server->publish({make_weights(1, 7)});
    std::vector<std::unique_ptr<Client>> clients;
    std::vector<Client*> all;
    for (int i = 0; i < 8; ++i) {
        clients.push_back(std::make_unique<Client>(fast_client_options(port)));
        all.push_back(clients.back().get());
    }
    const auto all_have = [&](float b2) {
        return std::all_of(all.begin(), all.end(), [&](Client* c) {
            return c->state() == ClientState::Connected && !c->weights().empty() &&
                   c->weights()[0].b2 == b2;
        });
    };
    ASSERT_TRUE(poll_until(all, [&] { return all_have(7); }));

    server.reset();  // the trainer goes away
    ASSERT_TRUE(poll_until(all, [&] {
        return std::all_of(all.begin(), all.end(),
                           [](Client* c) { return c->state() == ClientState::Reconnecting; });
    }));
    for (Client* c : all) {
        ASSERT_EQ(c->weights().size(), 1u);  // the last good weights stay
        EXPECT_EQ(c->weights()[0].b2, 7);
        EXPECT_TRUE(c->scene().has_value());
    }
    // Polling on while nobody listens: back-off, no crash, weights still there.
    poll_until(
        all, [] { return false; }, 300ms);

    server = std::make_unique<Server>(fast_server_options(log, port));
    server->set_scene(make_scene(1));
    server->publish({make_weights(1, 9)});  // generation 1 again: a fresh server
    ASSERT_TRUE(poll_until(
        all, [&] { return all_have(9); }, 5s))
        << all[0]->last_error();
    for (Client* c : all) EXPECT_EQ(c->counters().connects, 2u);
}

// A connection counts as good (and resets the reconnect back-off) once it has stayed up for
// backoff_reset_after, not when HELLO is answered: a trainer that refuses at once never resets it.
TEST(ProtocolClient, AConnectionThatStaysUpIsCountedGood) {
    LogSink log;
    Server server(fast_server_options(log));
    server.publish({make_weights(1, 1)});
    auto options = fast_client_options(server.port());
    options.backoff_reset_after = 300ms;
    Client client(options);
    ASSERT_TRUE(poll_until(client, [&] { return client.counters().connects == 1; }));
    ASSERT_TRUE(poll_until(client, [&] { return client.counters().good_connects == 1; }))
        << client.last_error();
    EXPECT_EQ(client.counters().disconnects, 0u);
}

// A scripted server: accepts one connection on an ephemeral port and lets the test write to it.
class FakeServer {
  public:
    FakeServer() : acceptor_(io_, {asio::ip::make_address("127.0.0.1"), 0}), socket_(io_) {}
    std::uint16_t port() const { return acceptor_.local_endpoint().port(); }
    // Accepts, reads the client's HELLO and GET_WEIGHTS (whatever arrives), answers HELLO.
    void accept_and_welcome() {
        acceptor_.accept(socket_);
        std::array<std::uint8_t, 4096> buffer;
        socket_.read_some(asio::buffer(buffer));
        send(encode(Welcome{"fake", false}));
    }
    void send(const std::vector<std::uint8_t>& bytes) { asio::write(socket_, asio::buffer(bytes)); }
    void close() { socket_.close(); }

  private:
    asio::io_context io_;
    asio::ip::tcp::acceptor acceptor_;
    asio::ip::tcp::socket socket_;
};

TEST(ProtocolClient, ServerThatDisconnectsMidFrameLeavesTheLastGoodWeights) {
    FakeServer fake;
    Client client(fast_client_options(fake.port()));
    std::thread script([&] {
        fake.accept_and_welcome();
        fake.send(encode(WeightsMessage{1, {make_weights(1, 1)}}));
        auto half = encode(WeightsMessage{2, {make_weights(1, 2)}});
        half.resize(half.size() / 2);
        fake.send(half);
        std::this_thread::sleep_for(50ms);
        fake.close();
    });
    const bool lost = poll_until(client, [&] {
        return client.counters().weight_updates == 1 && client.state() == ClientState::Reconnecting;
    });
    script.join();
    ASSERT_TRUE(lost) << client.last_error();
    EXPECT_NE(client.last_error().find("middle of a frame"), std::string::npos)
        << client.last_error();
    ASSERT_EQ(client.weights().size(), 1u);
    EXPECT_EQ(client.weights()[0].version, 1u);  // the half frame changed nothing
}

TEST(ProtocolClient, QuietServerMakesTheClientStaleThenReconnecting) {
    FakeServer fake;
    auto options = fast_client_options(fake.port());
    options.stale_after = 150ms;
    options.dead_after = 600ms;
    Client client(options);
    std::thread script([&] { fake.accept_and_welcome(); });
    ASSERT_TRUE(poll_until(client, [&] { return client.state() == ClientState::Connected; }));
    script.join();
    EXPECT_TRUE(poll_until(client, [&] { return client.state() == ClientState::Stale; }));
    EXPECT_TRUE(poll_until(client, [&] { return client.state() == ClientState::Reconnecting; }));
    EXPECT_NE(client.last_error().find("nothing heard"), std::string::npos);
}

TEST(ProtocolClient, PollNeverBlocksEvenWithNoServer) {
    LogSink log;
    std::uint16_t port;
    {
        Server gone(fast_server_options(log));  // a port that nobody listens on now
        port = gone.port();
    }
    Client client(fast_client_options(port));
    std::chrono::nanoseconds worst{0};
    for (int i = 0; i < 200; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        client.poll();
        worst = std::max(worst, std::chrono::steady_clock::now() - t0);
        std::this_thread::sleep_for(1ms);
    }
    EXPECT_NE(client.state(), ClientState::Connected);
    EXPECT_GT(client.counters().disconnects, 1u);  // it kept trying
    EXPECT_LT(worst, 50ms);  // generous: this only proves it does not wait on the network
}

TEST(ProtocolVolumeFetch, InterruptedFetchResumesAndIsHashChecked) {
    const auto volume = make_volume({181, 217, 181}, 0);
    const VolumeIdentity id = identify_volume(*volume);
    LogSink log;
    auto options = fast_server_options(log);
    options.volume_chunk_bytes = 256u << 10;
    auto server = std::make_unique<Server>(options);
    const std::uint16_t port = server->port();
    server->set_scene(make_scene(1, id));
    server->set_volume(volume);

    Client client(fast_client_options(port));
    ASSERT_TRUE(poll_until(client, [&] { return client.scene().has_value(); }));
    client.fetch_volume();
    ASSERT_TRUE(poll_until(client, [&] { return client.volume_progress().fraction() >= 0.3; }));
    server.reset();  // interrupted
    ASSERT_TRUE(poll_until(client, [&] { return client.state() == ClientState::Reconnecting; }));
    const auto stopped_at = client.volume_progress().received;
    EXPECT_GT(stopped_at, 0u);
    EXPECT_LT(stopped_at, id.voxel_bytes());
    EXPECT_EQ(client.volume_progress().state, FetchState::Fetching);

    options.listen.port = port;
    server = std::make_unique<Server>(options);
    server->set_scene(make_scene(1, id));
    server->set_volume(volume);
    ASSERT_TRUE(poll_until(
        client, [&] { return client.volume_progress().state != FetchState::Fetching; }, 20s))
        << client.last_error();
    const auto& p = client.volume_progress();
    ASSERT_EQ(p.state, FetchState::Done) << p.error;
    EXPECT_EQ(p.resumes, 1);
    EXPECT_EQ(p.chunk_bytes, id.voxel_bytes());  // resumed, not restarted: no byte came twice
    const auto fetched = client.fetched_volume();
    ASSERT_TRUE(fetched);
    EXPECT_EQ(fetched->dims(), volume->dims());
    EXPECT_EQ(fetched->spacing(), volume->spacing());
    EXPECT_EQ(volume_hash(*fetched), id.hash);
    EXPECT_EQ(test::values_of(*fetched), test::values_of(*volume));
    std::printf("fetched %llu bytes, interrupted at %llu, resumed once\n",
                static_cast<unsigned long long>(p.total),
                static_cast<unsigned long long>(stopped_at));
}

TEST(ProtocolVolumeFetch, AnotherVolumeAfterARestartStartsAFreshFetch) {
    const auto first = make_volume({64, 64, 64}, 0);
    const auto second = make_volume({64, 64, 64}, 1);
    LogSink log;
    auto options = fast_server_options(log);
    options.volume_chunk_bytes = 4096;
    auto server = std::make_unique<Server>(options);
    server->set_scene(make_scene(1, identify_volume(*first)));
    server->set_volume(first);
    auto client_options = fast_client_options(server->port());
    client_options.poll_budget = {};  // one handler per poll: the fetch cannot finish at once
    Client client(client_options);
    ASSERT_TRUE(poll_until(client, [&] { return client.scene().has_value(); }));
    client.fetch_volume();
    ASSERT_TRUE(poll_until(client, [&] { return client.volume_progress().received > 0; }));
    ASSERT_EQ(client.volume_progress().state, FetchState::Fetching);
    options.listen.port = server->port();
    server.reset();
    server = std::make_unique<Server>(options);
    server->set_scene(make_scene(2, identify_volume(*second)));
    server->set_volume(second);
    // Scene 2 restarts the fetch as it arrives, so Done after it means the second volume.
    ASSERT_TRUE(poll_until(
        client,
        [&] {
            return client.scene()->version == 2 &&
                   client.volume_progress().state == FetchState::Done;
        },
        5s))
        << client.volume_progress().error;
    EXPECT_EQ(test::values_of(*client.fetched_volume()), test::values_of(*second));
    auto change = client.take_scene_change();
    ASSERT_TRUE(change);
    EXPECT_TRUE(change->volume);
}

TEST(ProtocolVolumeFetch, BytesThatDoNotMatchTheHashAreRejected) {
    const auto volume = make_volume({8, 8, 8}, 0);
    VolumeIdentity claimed = identify_volume(*volume);
    claimed.hash ^= 0x10;  // what the scene promised is not what arrives
    VolumeFetch fetch;
    fetch.start(claimed);
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(volume->floats().data());
    fetch.accept(VolumeChunk{claimed.hash, 0, claimed.voxel_bytes(),
                             std::span(bytes, claimed.voxel_bytes())});
    EXPECT_EQ(fetch.progress().state, FetchState::Failed);
    EXPECT_NE(fetch.progress().error.find("hash mismatch"), std::string::npos);
    EXPECT_EQ(fetch.volume(), nullptr);
    // A chunk that skips ahead would leave a hole.
    VolumeFetch gap;
    gap.start(identify_volume(*volume));
    EXPECT_THROW(gap.accept(VolumeChunk{gap.identity().hash, 64, claimed.voxel_bytes(),
                                        std::span(bytes, 16)}),
                 ProtocolError);
}

TEST(ProtocolVolumeFetch, ServerWithoutTheVolumeSaysSo) {
    const auto volume = make_volume({8, 8, 8}, 0);
    LogSink log;
    Server server(fast_server_options(log));
    server.set_scene(make_scene(1, identify_volume(*volume)));  // but no set_volume
    Client client(fast_client_options(server.port()));
    ASSERT_TRUE(poll_until(client, [&] { return client.scene().has_value(); }));
    client.fetch_volume();
    ASSERT_TRUE(
        poll_until(client, [&] { return client.volume_progress().state == FetchState::Failed; }));
    EXPECT_NE(client.volume_progress().error.find("no volume"), std::string::npos);
    EXPECT_EQ(client.state(), ClientState::Connected);  // not a reason to hang up
}

}  // namespace
}  // namespace volpaint::protocol
