#pragma once
// What the server remembers per source address (not per connection, since a peer can open as
// many connections as it likes): token failures with their back-off, and a log-line budget; and
// the same two for all addresses together, since an attacker may have many.
// Internal to the protocol library; server thread only, so nothing here is locked.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <utility>

namespace volpaint::protocol {

struct PeerLimits {
    // After the n-th failed token, the next token from that address is checked no sooner than
    // backoff_initial * 2^(n-1), at most backoff_max, later; forgotten after backoff_forget
    // without a failure, or at once on a success.
    std::chrono::milliseconds backoff_initial{100};
    std::chrono::milliseconds backoff_max{2000};
    std::chrono::milliseconds backoff_forget{60000};
    // Failed tokens from all addresses together: guess_burst at once, then guesses_per_second.
    // Beyond it every token comparison, from any address, waits for the budget: an attacker
    // with 1000 addresses guesses 10 times a second, not 800. A right token costs nothing, and
    // an address that presented one within trusted_for is not held by this budget (its own
    // back-off still holds), so renderers already known are not locked out by a flood.
    double guess_burst = 64;
    double guesses_per_second = 10;
    std::chrono::milliseconds trusted_for{3600 * 1000};
    // Token buckets of log lines about peers: per address log_burst at once, then
    // log_per_second; and, since an attacker may have many addresses, for all addresses together.
    double log_burst = 20;
    double log_per_second = 5;
    double log_burst_all = 200;
    double log_per_second_all = 50;
};

// A token bucket: burst at once, refilled at rate per second (log lines, token guesses).
class RateBucket {
  public:
    using Clock = std::chrono::steady_clock;
    bool take(double burst, double rate, Clock::time_point now);   // false: over; counted
    bool spend(double burst, double rate, Clock::time_point now);  // take(), nothing counted
    void count_suppressed(std::uint64_t lines) { suppressed_ += lines; }
    std::uint64_t take_suppressed() { return std::exchange(suppressed_, 0); }
    // Takes one even from an empty bucket (a debt the refill pays first).
    void charge(double burst, double rate, Clock::time_point now);
    // When the bucket holds one again: now, or later.
    Clock::time_point ready_at(double burst, double rate, Clock::time_point now) const;
    bool full(double burst, double rate, Clock::time_point now) const {
        return tokens_at(burst, rate, now) >= burst;
    }
    // Nothing to remember: never used, or full again with nothing left to report.
    bool idle(double burst) const { return !started_ || (tokens_ >= burst && suppressed_ == 0); }
    // The lines refused since the last call, once a summary line fits again; else 0.
    std::uint64_t take_summary(double burst, double rate, Clock::time_point now);

  private:
    void refill(double burst, double rate, Clock::time_point now);
    double tokens_at(double burst, double rate, Clock::time_point now) const;
    double tokens_ = 0;
    Clock::time_point refilled_{};
    bool started_ = false;
    std::uint64_t suppressed_ = 0;
};

class PeerTable {
  public:
    using Clock = std::chrono::steady_clock;
    using Log = std::function<void(const std::string&)>;

    PeerTable() = default;
    explicit PeerTable(PeerLimits limits) : limits_(limits) {}

    // When a token from this address may next be compared (now or earlier: at once): after its
    // own back-off, and once the budget of failures from all addresses has room.
    Clock::time_point token_check_at(const std::string& address, Clock::time_point now) const;
    // True when this failure used up the all-addresses budget, and had not since it last was
    // full again: worth one log line.
    bool token_failed(const std::string& address, Clock::time_point now);
    void token_accepted(const std::string& address, Clock::time_point now);

    // Logs line if its address and all addresses together still have budget; returns false
    // when it was dropped. Before a line, a summary of what its address had dropped. Summaries
    // are lines too: each takes from the all-addresses budget, and one that does not fit is
    // folded into the all-peers count, so the log's total stays bounded however many
    // addresses there are.
    bool log(const std::string& address, const std::string& line, Clock::time_point now,
             const Log& sink);
    // Summaries of dropped lines where the budget has room again, then one line for all peers
    // (what did not fit); forgets idle addresses.
    void sweep(Clock::time_point now, const Log& sink);

    std::size_t size() const { return peers_.size(); }

  private:
    void summarise(const std::string& address, std::uint64_t suppressed, Clock::time_point now,
                   const Log& sink);

    struct Peer {
        unsigned failures = 0;
        Clock::time_point next_token_check{};
        Clock::time_point last_failure{};
        Clock::time_point trusted_until{};  // presented the right token recently
        RateBucket lines;
    };

    PeerLimits limits_;
    std::unordered_map<std::string, Peer> peers_;
    RateBucket all_lines_;
    RateBucket guesses_;  // failed tokens from all addresses
    bool guesses_reported_ = false;
};

}  // namespace volpaint::protocol
