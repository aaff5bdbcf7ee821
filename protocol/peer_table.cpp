#include "protocol/peer_table.h"

#include <algorithm>

namespace volpaint::protocol {

PeerTable::Peer& PeerTable::peer(const std::string& address) {
    return peers_[address];
}

PeerTable::Clock::time_point PeerTable::token_check_at(const std::string& address) const {
    const auto it = peers_.find(address);
    return it == peers_.end() ? Clock::time_point{} : it->second.next_token_check;
}

void PeerTable::token_failed(const std::string& address, Clock::time_point now) {
    Peer& p = peer(address);
    p.failures = std::min(p.failures + 1, 30u);  // 2^30 * anything is past any cap
    auto delay = limits_.backoff_initial * (std::int64_t{1} << (p.failures - 1));
    delay = std::min(delay, limits_.backoff_max);
    p.next_token_check = now + delay;
    p.last_failure = now;
}

void PeerTable::token_accepted(const std::string& address) {
    const auto it = peers_.find(address);
    if (it == peers_.end()) return;
    it->second.failures = 0;
    it->second.next_token_check = {};
}

void PeerTable::refill(Peer& p, Clock::time_point now) const {
    if (!p.log_started) {
        p.log_started = true;
        p.log_tokens = limits_.log_burst;
    } else {
        const double seconds = std::chrono::duration<double>(now - p.log_refilled).count();
        p.log_tokens = std::min(limits_.log_burst, p.log_tokens + seconds * limits_.log_per_second);
    }
    p.log_refilled = now;
}

void PeerTable::report_suppressed(const std::string& address, Peer& p, const Log& sink) {
    sink("protocol server: " + std::to_string(p.suppressed) + " log lines about " + address +
         " suppressed (over its rate limit)");
    p.suppressed = 0;
}

bool PeerTable::log(const std::string& address, const std::string& line, Clock::time_point now,
                    const Log& sink) {
    Peer& p = peer(address);
    refill(p, now);
    if (p.log_tokens < 1) {
        ++p.suppressed;
        return false;
    }
    p.log_tokens -= 1;
    if (p.suppressed > 0) report_suppressed(address, p, sink);
    sink(line);
    return true;
}

void PeerTable::sweep(Clock::time_point now, const Log& sink) {
    for (auto it = peers_.begin(); it != peers_.end();) {
        Peer& p = it->second;
        refill(p, now);
        if (p.suppressed > 0 && p.log_tokens >= 1) {
            p.log_tokens -= 1;
            report_suppressed(it->first, p, sink);
        }
        if (p.failures > 0 && now - p.last_failure > limits_.backoff_forget) {
            p.failures = 0;
            p.next_token_check = {};
        }
        const bool idle = p.failures == 0 && p.suppressed == 0 && p.log_tokens >= limits_.log_burst;
        it = idle ? peers_.erase(it) : std::next(it);
    }
}

}  // namespace volpaint::protocol
