#include "protocol/peer_table.h"

#include <algorithm>
#include <utility>

namespace volpaint::protocol {

void LogBucket::refill(double burst, double rate, Clock::time_point now) {
    if (!started_) {
        started_ = true;
        tokens_ = burst;
    } else {
        const double seconds = std::chrono::duration<double>(now - refilled_).count();
        tokens_ = std::min(burst, tokens_ + seconds * rate);
    }
    refilled_ = now;
}

bool LogBucket::take(double burst, double rate, Clock::time_point now) {
    refill(burst, rate, now);
    if (tokens_ < 1) {
        ++suppressed_;
        return false;
    }
    tokens_ -= 1;
    return true;
}

std::uint64_t LogBucket::take_summary(double burst, double rate, Clock::time_point now) {
    refill(burst, rate, now);
    if (suppressed_ == 0 || tokens_ < 1) return 0;
    tokens_ -= 1;
    return std::exchange(suppressed_, 0);
}

namespace {

void report(std::uint64_t suppressed, const std::string& about, const PeerTable::Log& sink) {
    if (suppressed == 0) return;
    sink("protocol server: " + std::to_string(suppressed) + " log lines about " + about +
         " suppressed (over the rate limit)");
}

}  // namespace

PeerTable::Clock::time_point PeerTable::token_check_at(const std::string& address) const {
    const auto it = peers_.find(address);
    return it == peers_.end() ? Clock::time_point{} : it->second.next_token_check;
}

void PeerTable::token_failed(const std::string& address, Clock::time_point now) {
    Peer& p = peers_[address];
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

bool PeerTable::log(const std::string& address, const std::string& line, Clock::time_point now,
                    const Log& sink) {
    const PeerLimits& l = limits_;
    Peer& p = peers_[address];
    if (!p.lines.take(l.log_burst, l.log_per_second, now)) return false;
    if (!all_lines_.take(l.log_burst_all, l.log_per_second_all, now)) return false;
    report(p.lines.take_summary(l.log_burst, l.log_per_second, now), address, sink);
    sink(line);
    return true;
}

void PeerTable::sweep(Clock::time_point now, const Log& sink) {
    const PeerLimits& l = limits_;
    report(all_lines_.take_summary(l.log_burst_all, l.log_per_second_all, now), "all peers", sink);
    for (auto it = peers_.begin(); it != peers_.end();) {
        Peer& p = it->second;
        report(p.lines.take_summary(l.log_burst, l.log_per_second, now), it->first, sink);
        if (p.failures > 0 && now - p.last_failure > l.backoff_forget) {
            p.failures = 0;
            p.next_token_check = {};
        }
        const bool idle = p.failures == 0 && p.lines.idle(l.log_burst);
        it = idle ? peers_.erase(it) : std::next(it);
    }
}

}  // namespace volpaint::protocol
