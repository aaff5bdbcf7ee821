// The trainer's server (trainer/engine/weight_server.h) when the window opens another volume:
// the scene names the new volume and a renderer's fetch gets its voxels, over real sockets on
// 127.0.0.1.
#include "trainer/engine/weight_server.h"

#include <gtest/gtest.h>

#include "common/volume/phantom.h"
#include "protocol/client.h"
#include "tests/protocol_test_support.h"
#include "tests/volume_values.h"
#include "trainer/engine/engine.h"

namespace volpaint {
namespace {

using namespace protocol;
using namespace std::chrono_literals;

std::unique_ptr<Engine> engine_on(int size, std::uint64_t seed) {
    auto volume = std::make_shared<const Volume>(make_head_phantom(size, seed).volume);
    return std::make_unique<Engine>(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
}

TEST(WeightServer, AVolumeOpenedInTheWindowIsNamedInTheSceneAndServed) {
    const auto first = engine_on(24, 1), second = engine_on(28, 2);
    testing::LogSink log;
    WeightServer server(*first, testing::fast_server_options(log));
    Client client(testing::fast_client_options(server.server().port()));
    ASSERT_TRUE(testing::poll_until(client, [&] { return client.scene().has_value(); }));
    EXPECT_EQ(client.scene()->volume.hash, identify_volume(first->volume()).hash);

    // The fetch's request names the first volume and crosses the scene that names the second:
    // the server's "not this volume" answers the old request and must not fail the new fetch.
    client.fetch_volume();
    server.update_scene(*second);
    ASSERT_TRUE(testing::poll_until(
        client,
        [&] {
            return client.scene()->volume.hash == identify_volume(second->volume()).hash &&
                   client.volume_progress().state == FetchState::Done;
        },
        5s))
        << client.volume_progress().error;
    EXPECT_EQ(test::values_of(*client.fetched_volume()), test::values_of(second->volume()));
    EXPECT_EQ(client.fetched_volume()->dims(), (Dims{28, 28, 28}));
}

}  // namespace
}  // namespace volpaint
