// The window's "Serve to renderers" toggle underneath (trainer/window/serve_control.h): started
// and stopped while the trainer runs, over real sockets on 127.0.0.1, and the command line it
// offers for the render PC.
#include "trainer/window/serve_control.h"

#include <gtest/gtest.h>

#include "common/volume/phantom.h"
#include "protocol/client.h"
#include "tests/protocol_test_support.h"
#include "trainer/engine/engine.h"

namespace volpaint {
namespace {

using namespace protocol;

std::unique_ptr<Engine> phantom_engine() {
    auto volume = std::make_shared<const Volume>(make_head_phantom(24, 1).volume);
    return std::make_unique<Engine>(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
}

ServeSettings on_loopback(std::uint16_t port) {
    ServeSettings s;
    s.listen = {"127.0.0.1", port};
    s.token.token = "s3cret";
    return s;
}

std::uint16_t port_of(const ServeInfo& info) {
    return static_cast<std::uint16_t>(std::stoi(info.address.substr(info.address.rfind(':') + 1)));
}

TEST(ServeControl, StartsServesAndStopsWhileTheTrainerRuns) {
    const auto engine = phantom_engine();
    ServeControl serve(on_loopback(0));
    EXPECT_FALSE(serve.serving());
    serve.start(*engine);
    ASSERT_TRUE(serve.serving());
    const ServeInfo info = serve.info();
    const std::uint16_t port = port_of(info);
    EXPECT_EQ(info.token, "s3cret");
    EXPECT_TRUE(info.tls_fingerprint.empty());  // loopback: --tls auto is off
    EXPECT_EQ(
        info.renderer_command,
        "VOLPAINT_TOKEN=s3cret volpaint-renderer --connect 127.0.0.1:" + std::to_string(port));
    {
        Client client(testing::fast_client_options(port, "s3cret"));
        ASSERT_TRUE(testing::poll_until(client, [&] { return client.scene().has_value(); }));
    }
    serve.stop();
    EXPECT_FALSE(serve.serving());
    EXPECT_THROW(testing::RawPeer peer(port), std::exception);  // the port is closed
    serve.start(*engine);                                       // and on again
    EXPECT_TRUE(serve.serving());
}

TEST(ServeControl, APortInUseIsRefusedWithTheAddressAndLeavesItOff) {
    const auto engine = phantom_engine();
    ServeControl first(on_loopback(0));
    first.start(*engine);
    const std::uint16_t port = port_of(first.info());
    ServeControl second(on_loopback(port));
    try {
        second.start(*engine);
        FAIL() << "a second server bound the same port";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find(std::to_string(port)), std::string::npos) << e.what();
    }
    EXPECT_FALSE(second.serving());
    EXPECT_NE(second.refusal().find(std::to_string(port)), std::string::npos) << second.refusal();
    EXPECT_TRUE(second.info().address.empty());
}

TEST(ServeControl, TheRendererCommandCarriesTheFlagsItsAutoWouldNotGuess) {
    const HostPort remote{"paint-pc", 47800}, local{"127.0.0.1", 47800};
    const std::string fp = "SHA256:AB:CD";
    EXPECT_EQ(renderer_command_line(remote, TokenHint{"~/.volpaint-token", ""}, fp),
              "volpaint-renderer --connect paint-pc:47800 --token-file ~/.volpaint-token "
              "--tls-fingerprint SHA256:AB:CD");
    EXPECT_EQ(
        renderer_command_line(local, {}, fp),
        "volpaint-renderer --connect 127.0.0.1:47800 --tls on --tls-fingerprint SHA256:AB:CD");
    EXPECT_EQ(renderer_command_line(remote, {}, ""),
              "volpaint-renderer --connect paint-pc:47800 --tls off");
    EXPECT_EQ(renderer_command_line(local, TokenHint{"", "a b'c"}, ""),
              "VOLPAINT_TOKEN='a b'\\''c' volpaint-renderer --connect 127.0.0.1:47800");
}

TEST(ServeControl, AnAnyAddressBindIsReachedByThisMachinesName) {
    EXPECT_EQ(reachable_address({"127.0.0.1", 1}, 47801).to_string(), "127.0.0.1:47801");
    const HostPort any = reachable_address({"0.0.0.0", 0}, 47802);
    EXPECT_NE(any.host, "0.0.0.0");
    EXPECT_FALSE(any.host.empty());
    EXPECT_EQ(any.port, 47802);
}

}  // namespace
}  // namespace volpaint
