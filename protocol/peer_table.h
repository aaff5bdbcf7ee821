#pragma once
// What the server remembers per source address (not per connection, since a peer can open as
// many connections as it likes): token failures with their back-off, and a log-line budget.
// Internal to the protocol library; server thread only, so nothing here is locked.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>

namespace volpaint::protocol {

struct PeerLimits {
    // After the n-th failed token, the next token from that address is checked no sooner than
    // backoff_initial * 2^(n-1), at most backoff_max, later; forgotten after backoff_forget
    // without a failure, or at once on a success.
    std::chrono::milliseconds backoff_initial{100};
    std::chrono::milliseconds backoff_max{2000};
    std::chrono::milliseconds backoff_forget{60000};
    // Token buckets of log lines about peers: per address log_burst at once, then
    // log_per_second; and, since an attacker may have many addresses, for all addresses together.
    double log_burst = 20;
    double log_per_second = 5;
    double log_burst_all = 200;
    double log_per_second_all = 50;
};

// Lines allowed at most: burst at once, refilled at rate per second.
class LogBucket {
  public:
    using Clock = std::chrono::steady_clock;
    bool take(double burst, double rate, Clock::time_point now);  // false: over; counted
    // Nothing to remember: never used, or full again with nothing left to report.
    bool idle(double burst) const { return !started_ || (tokens_ >= burst && suppressed_ == 0); }
    // The lines refused since the last call, once a summary line fits again; else 0.
    std::uint64_t take_summary(double burst, double rate, Clock::time_point now);

  private:
    void refill(double burst, double rate, Clock::time_point now);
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

    // When a token from this address may next be compared (now or earlier: at once).
    Clock::time_point token_check_at(const std::string& address) const;
    void token_failed(const std::string& address, Clock::time_point now);
    void token_accepted(const std::string& address);

    // Logs line if its address and all addresses together still have budget; returns false
    // when it was dropped. Before a line, a summary of what its address had dropped.
    bool log(const std::string& address, const std::string& line, Clock::time_point now,
             const Log& sink);
    // Summaries of dropped lines where the budget has room again; forgets idle addresses.
    void sweep(Clock::time_point now, const Log& sink);

    std::size_t size() const { return peers_.size(); }

  private:
    struct Peer {
        unsigned failures = 0;
        Clock::time_point next_token_check{};
        Clock::time_point last_failure{};
        LogBucket lines;
    };

    PeerLimits limits_;
    std::unordered_map<std::string, Peer> peers_;
    LogBucket all_lines_;
};

}  // namespace volpaint::protocol
