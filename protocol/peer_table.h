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
    // Token bucket of log lines per address: log_burst at once, then log_per_second.
    double log_burst = 20;
    double log_per_second = 5;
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

    // Logs line if the address still has budget; before it, how many of its lines were dropped.
    // Returns false when the line itself was dropped.
    bool log(const std::string& address, const std::string& line, Clock::time_point now,
             const Log& sink);
    // Summaries of suppressed lines whose address has budget again; forgets idle addresses.
    void sweep(Clock::time_point now, const Log& sink);

    std::size_t size() const { return peers_.size(); }

  private:
    struct Peer {
        unsigned failures = 0;
        Clock::time_point next_token_check{};
        Clock::time_point last_failure{};
        double log_tokens = 0;
        Clock::time_point log_refilled{};
        std::uint64_t suppressed = 0;
        bool log_started = false;
    };
    Peer& peer(const std::string& address);
    void refill(Peer& p, Clock::time_point now) const;
    static void report_suppressed(const std::string& address, Peer& p, const Log& sink);

    PeerLimits limits_;
    std::unordered_map<std::string, Peer> peers_;
};

}  // namespace volpaint::protocol
