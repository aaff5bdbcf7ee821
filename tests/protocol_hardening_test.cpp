// The server against hostile peers that play by the framing rules: floods of connections that
// never send HELLO, token guessing, and text meant to forge or flood the trainer's log. Real
// sockets on 127.0.0.0/8; each peer picks its source address to stand for a host of its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "protocol/log_text.h"
#include "protocol_test_support.h"

namespace volpaint::protocol {
namespace {

using namespace testing;
using Clock = std::chrono::steady_clock;

std::string host(int a, int b) {
    return "127.0." + std::to_string(a) + "." + std::to_string(b);
}

ServerOptions hardened_options(LogSink& log, const std::string& token) {
    auto o = fast_server_options(log);
    o.token = token;
    o.handshake_timeout = 10s;  // only the budgets, not the timeout, may clear silent peers here
    o.max_clients = 8;
    o.max_handshakes = 16;
    o.max_handshakes_per_address = 4;
    return o;
}

bool client_gets_weights(Client& client, std::uint64_t generation) {
    return poll_until(client, [&] { return client.weights_generation() == generation; });
}

// Silent connections, more than max_clients of them, from many hosts and from the
// renderer's own, must not keep a renderer with the right token out.
TEST(ProtocolHandshakeBudget, SilentConnectionsCannotLockOutAnAuthenticatedClient) {
    LogSink log;
    Server server(hardened_options(log, "secret"));
    server.publish({make_weights(1, 1)});
    std::vector<std::unique_ptr<RawPeer>> silent;
    for (int i = 0; i < 200; ++i)
        silent.push_back(std::make_unique<RawPeer>(server.port(), host(1, 1 + i % 50)));
    for (int i = 0; i < 20; ++i) silent.push_back(std::make_unique<RawPeer>(server.port()));

    Client client(fast_client_options(server.port(), "secret"));
    EXPECT_TRUE(client_gets_weights(client, 1)) << client.last_error() << "\n" << log.text();
    const auto stats = server.stats();
    EXPECT_LE(stats.handshaking, 16u);
    EXPECT_GE(stats.handshakes_evicted, 220u - 16u);
    // Nor does a flood after it got in disconnect it: connections past HELLO are not evictable.
    for (int i = 0; i < 40; ++i) silent.push_back(std::make_unique<RawPeer>(server.port()));
    const auto generation = server.publish({make_weights(1, 2)});
    EXPECT_TRUE(client_gets_weights(client, generation));
    EXPECT_EQ(client.counters().disconnects, 0u) << client.last_error();
}

TEST(ProtocolHandshakeBudget, TheOldestHandshakeIsDroppedFirst) {
    LogSink log;
    auto options = hardened_options(log, "");
    options.max_handshakes = 3;
    options.max_handshakes_per_address = 2;
    Server server(options);
    RawPeer a1(server.port(), host(2, 1)), a2(server.port(), host(2, 1));
    RawPeer a3(server.port(), host(2, 1));  // its address is over 2: a1 goes
    auto error = a1.read_frame_of(MessageType::Error);
    ASSERT_TRUE(error) << log.text();
    EXPECT_EQ(decode_error(*error).code, "handshake_timeout");
    EXPECT_TRUE(a1.closed_by_server());
    RawPeer b1(server.port(), host(2, 2));  // a2 a3 b1: the total budget is full now
    EXPECT_FALSE(a2.closed_by_server(200ms));
    RawPeer b2(server.port(), host(2, 3));  // over the total: the oldest of all, a2, goes
    EXPECT_TRUE(a2.read_frame_of(MessageType::Error)) << log.text();
    EXPECT_FALSE(a3.closed_by_server(200ms));
    EXPECT_FALSE(b1.closed_by_server(10ms));
    // The survivors still complete their handshakes.
    a3.hello();
    b2.hello();
    EXPECT_TRUE(a3.read_frame_of(MessageType::Hello));
    EXPECT_TRUE(b2.read_frame_of(MessageType::Hello));
    EXPECT_EQ(server.stats().handshakes_evicted, 2u);
}

// Each wrong token from an address delays the next comparison for that address.
class ProtocolTokenBackoff : public ::testing::Test {
  protected:
    void SetUp() override {
        auto options = hardened_options(log_, "secret");
        options.peer_limits.backoff_initial = 50ms;
        options.peer_limits.backoff_max = 800ms;
        server_ = std::make_unique<Server>(options);
        server_->publish({make_weights(1, 1)});
    }
    // The time from HELLO to the server's answer (HELLO or ERROR), and that answer's type.
    std::pair<std::chrono::milliseconds, MessageType> attempt(const std::string& from,
                                                              const std::string& token) {
        RawPeer peer(server_->port(), from);
        const auto t0 = Clock::now();
        peer.hello(token);
        auto answer = peer.read_frame(5s);
        EXPECT_TRUE(answer) << log_.text();
        return {std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0),
                answer ? answer->type : MessageType::Error};
    }

    LogSink log_;
    std::unique_ptr<Server> server_;
};

TEST_F(ProtocolTokenBackoff, WrongGuessesTakeTheBackoffAndOtherAddressesDoNot) {
    const auto guesser = host(3, 1);
    const auto t0 = Clock::now();
    for (int i = 0; i < 6; ++i) EXPECT_EQ(attempt(guesser, "guess").second, MessageType::Error);
    // Delays after failures 1..5: 50 + 100 + 200 + 400 + 800 ms.
    EXPECT_GE(Clock::now() - t0, 1500ms);
    EXPECT_EQ(server_->stats().token_failures, 6u);

    // The guesser's address now waits 800 ms even with the right token; another host does not.
    // Compared with each other, not with a fixed bound, so a loaded machine cannot fail it.
    const auto [other_ms, other_type] = attempt(host(3, 2), "secret");
    EXPECT_EQ(other_type, MessageType::Hello);
    const auto [same_ms, same_type] = attempt(guesser, "secret");
    EXPECT_EQ(same_type, MessageType::Hello);
    EXPECT_GE(same_ms, 600ms);
    EXPECT_LT(other_ms, same_ms);
    // A success resets the address.
    EXPECT_LT(attempt(guesser, "secret").first, same_ms);
}

TEST_F(ProtocolTokenBackoff, ParallelGuessesAreComparedOneAtATimeWithoutStallingTheServer) {
    Client good(fast_client_options(server_->port(), "secret"));
    ASSERT_TRUE(client_gets_weights(good, 1));
    std::vector<std::unique_ptr<RawPeer>> guesses;
    const auto t0 = Clock::now();
    for (int i = 0; i < 4; ++i) {
        guesses.push_back(std::make_unique<RawPeer>(server_->port(), host(3, 3)));
        guesses.back()->hello("guess" + std::to_string(i));
    }
    // While the guesses wait out their back-off, the server thread keeps serving.
    EXPECT_TRUE(client_gets_weights(good, server_->publish({make_weights(1, 2)})));
    for (auto& g : guesses) {
        auto e = g->read_frame_of(MessageType::Error, 5s);
        ASSERT_TRUE(e) << log_.text();
        EXPECT_EQ(decode_error(*e).code, "unauthorized");
    }
    EXPECT_GE(Clock::now() - t0, 350ms);  // 50 + 100 + 200 ms between the four comparisons
    EXPECT_EQ(good.counters().disconnects, 0u);
}

TEST(ProtocolTokenBackoffLimit, AHelloHeldPastTheHandshakeTimeoutIsRefused) {
    LogSink log;
    auto options = fast_server_options(log);
    options.token = "secret";
    options.handshake_timeout = 300ms;
    options.peer_limits.backoff_initial = 5s;
    options.peer_limits.backoff_max = 5s;
    Server server(options);
    RawPeer first(server.port(), host(3, 9));
    first.hello("guess");
    ASSERT_TRUE(first.read_frame_of(MessageType::Error));
    RawPeer second(server.port(), host(3, 9));
    const auto t0 = Clock::now();
    second.hello("secret");
    auto error = second.read_frame_of(MessageType::Error);
    ASSERT_TRUE(error) << log.text();
    const auto e = decode_error(*error);
    EXPECT_EQ(e.code, "unauthorized");
    EXPECT_NE(e.reason.find("too many wrong tokens"), std::string::npos) << e.reason;
    EXPECT_GE(Clock::now() - t0, 250ms);
    EXPECT_LT(Clock::now() - t0, 2s);
    EXPECT_TRUE(second.closed_by_server());
}

// Peer text in the log is escaped and capped.
TEST(ProtocolLogText, EscapesControlCharactersAndCapsLength) {
    EXPECT_EQ(log_safe("renderer-1"), "renderer-1");
    EXPECT_EQ(log_safe("a\nprotocol server: forged"), "a\\x0aprotocol server: forged");
    EXPECT_EQ(log_safe("\x1b[31mred\r"), "\\x1b[31mred\\x0d");
    EXPECT_EQ(log_safe("back\\slash\x7f\xff"), "back\\\\slash\\x7f\\xff");
    EXPECT_EQ(log_safe(std::string("nul\0in", 6)), "nul\\x00in");

    const std::string big(60000, 'A');
    const auto cut = log_safe(big);
    EXPECT_EQ(cut, std::string(kMaxPeerTextInLog, 'A') + "... (60000 bytes)");
    // The cut never splits an escape: 5 bytes of text, 4-byte escapes, room for 10 bytes.
    EXPECT_EQ(log_safe("\n\n\n\n\n", 10), "\\x0a\\x0a... (5 bytes)");
}

void expect_clean_lines(const std::string& text) {
    std::size_t start = 0;
    while (start < text.size()) {
        const auto end = text.find('\n', start);
        const auto line = text.substr(start, end - start);
        EXPECT_TRUE(std::none_of(line.begin(), line.end(), [](char c) {
            return (unsigned char)c < 0x20 || c == 0x7f;
        })) << log_safe(line, 400);
        EXPECT_LT(line.size(), 1000u) << log_safe(line, 400);
        start = end + 1;
    }
}

TEST(ProtocolServerLog, PeerTextCannotForgeLinesOrFloodTheLog) {
    LogSink log;
    Server server(fast_server_options(log));
    RawPeer peer(server.port());
    peer.hello({}, "evil\nprotocol server: forged line\x1b[2J");
    ASSERT_TRUE(peer.read_frame_of(MessageType::Hello));
    std::string reason(60000, 'x');
    reason.replace(100, 40, "\nprotocol server: listening on 6.6.6.6\x1b[0m");
    for (int i = 0; i < 500; ++i) peer.send(encode(ErrorMessage{"evil\r\n", reason, false}));
    ASSERT_TRUE(wait_until([&] { return server.stats().log_lines_suppressed >= 400; }, 5s))
        << server.stats().log_lines_suppressed;
    // After a second the budget has room for the summary.
    EXPECT_TRUE(wait_until([&] { return log.text().find("suppressed") != std::string::npos; }, 3s));
    const std::string text = log.text();
    expect_clean_lines(text);
    EXPECT_LT(text.size(), 20000u);  // 500 lines of 60 kB would be 30 MB
    EXPECT_NE(text.find("(evil\\x0aprotocol server: forged line\\x1b[2J)"), std::string::npos)
        << text;
    EXPECT_NE(text.find("\\x0aprotocol server: listening on 6.6.6.6\\x1b[0m"), std::string::npos);
    EXPECT_NE(text.find("... (" + std::to_string(reason.size()) + " bytes)"), std::string::npos);
}

TEST(ProtocolServerLog, OneNoisyHostDoesNotSilenceAnother) {
    LogSink log;
    Server server(fast_server_options(log));
    // Many connections, one line each ("refusing ..."), all from one host.
    for (int i = 0; i < 100; ++i) {
        RawPeer bad(server.port(), host(4, 1));
        bad.send_text("garbage");
        bad.closed_by_server();
    }
    RawPeer other(server.port(), host(4, 2));
    other.send_text("garbage");
    EXPECT_TRUE(other.closed_by_server());
    EXPECT_TRUE(wait_until([&] { return log.text().find("127.0.4.2") != std::string::npos; }, 2s));
    EXPECT_GE(server.stats().log_lines_suppressed, 50u);
}

TEST(ProtocolServerLog, ManyHostsShareOneBudgetForAll) {
    LogSink log;
    auto options = fast_server_options(log);
    options.peer_limits.log_burst_all = 30;
    options.peer_limits.log_per_second_all = 1;
    Server server(options);
    for (int i = 0; i < 100; ++i) {  // one line each, from 100 hosts
        RawPeer bad(server.port(), host(5, 1 + i));
        bad.send_text("garbage");
        bad.closed_by_server();
    }
    EXPECT_GE(server.stats().log_lines_suppressed, 50u);
    EXPECT_TRUE(wait_until([&] {
        return log.text().find("about all peers suppressed") != std::string::npos;
    })) << log.text();
}

std::size_t line_count(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Each address's "N lines suppressed" summary is a line of the all-peers budget too: 300 noisy
// addresses add at most one aggregate line a second, not 300 summaries.
TEST(ProtocolServerLog, SummariesOfManyHostsStayInsideTheBudgetForAll) {
    LogSink log;
    auto options = fast_server_options(log);
    options.peer_limits.log_burst = 1;
    options.peer_limits.log_per_second = 1;
    options.peer_limits.log_burst_all = 30;
    options.peer_limits.log_per_second_all = 2;
    const auto t0 = Clock::now();
    Server server(options);
    for (int i = 0; i < 300; ++i)
        for (int k = 0; k < 3; ++k) {  // one line each, so two suppressed per address
            RawPeer bad(server.port(), host(8 + i / 250, 1 + i % 250));
            bad.send_text("garbage");
            bad.closed_by_server();
        }
    // Every per-address budget has room again after a second: the sweeps have summarised.
    std::this_thread::sleep_for(2500ms);
    const std::string text = log.text();
    const double seconds = seconds_since(t0);
    // The burst, the rate, one aggregate line per sweep (1 s), and the start-up line.
    EXPECT_LE(double(line_count(text)), 30 + 2 * seconds + (seconds + 1) + 1) << text;
    EXPECT_NE(text.find("about all peers suppressed"), std::string::npos) << text;
    EXPECT_GE(server.stats().log_lines_suppressed, 600u);
}

// Guesses from many addresses, one each (so no address's own back-off holds them), share one
// budget of failures: 200 addresses do not get 200 guesses at once.
TEST(ProtocolTokenBudget, GuessesFromManyAddressesShareOneBudget) {
    LogSink log;
    auto options = hardened_options(log, "secret");
    options.max_handshakes = 256;
    options.peer_limits.guess_burst = 20;
    options.peer_limits.guesses_per_second = 5;
    Server server(options);
    server.publish({make_weights(1, 1)});
    const auto t0 = Clock::now();
    // A renderer known to this trainer before the flood.
    Client known(fast_client_options(server.port(), "secret"));
    ASSERT_TRUE(client_gets_weights(known, 1)) << known.last_error();

    std::vector<std::unique_ptr<RawPeer>> guessers;
    for (int i = 0; i < 200; ++i) {
        guessers.push_back(std::make_unique<RawPeer>(server.port(), host(9, 1 + i)));
        guessers.back()->hello("guess" + std::to_string(i));
    }
    ASSERT_TRUE(wait_until([&] { return server.stats().token_failures >= 20; }, 10s));
    std::this_thread::sleep_for(1s);
    const auto failures = server.stats().token_failures;
    const double seconds = seconds_since(t0);
    // The burst and the rate since the first guess, plus one compared in the same instant.
    EXPECT_LE(double(failures), 20 + 5 * seconds + 1) << failures << " in " << seconds << " s";
    EXPECT_LT(failures, 200u);
    const std::string text = log.text();
    const std::string line = "wrong tokens from all addresses over the budget";
    const auto said = text.find(line);
    EXPECT_NE(said, std::string::npos) << text;
    EXPECT_EQ(text.find(line, said + 1), std::string::npos) << text;  // once

    // The known renderer's address is not held by the flood's budget.
    Client again(fast_client_options(server.port(), "secret"));
    EXPECT_TRUE(client_gets_weights(again, 1)) << again.last_error();
}

}  // namespace
}  // namespace volpaint::protocol
