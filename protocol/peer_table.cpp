#include "protocol/peer_table.h"

#include <algorithm>
#include <utility>

namespace volpaint::protocol {

void RateBucket::refill(double burst, double rate, Clock::time_point now) {
    if (!started_) {
        started_ = true;
        tokens_ = burst;
    } else {
        const double seconds = std::chrono::duration<double>(now - refilled_).count();
        tokens_ = std::min(burst, tokens_ + seconds * rate);
    }
    refilled_ = now;
}

bool RateBucket::spend(double burst, double rate, Clock::time_point now) {
    refill(burst, rate, now);
    if (tokens_ < 1) return false;
    tokens_ -= 1;
    return true;
}

bool RateBucket::take(double burst, double rate, Clock::time_point now) {
    if (spend(burst, rate, now)) return true;
    ++suppressed_;
    return false;
}

double RateBucket::tokens_at(double burst, double rate, Clock::time_point now) const {
    if (!started_) return burst;
    const double seconds = std::chrono::duration<double>(now - refilled_).count();
    return std::min(burst, tokens_ + seconds * rate);
}

void RateBucket::charge(double burst, double rate, Clock::time_point now) {
    refill(burst, rate, now);
    tokens_ -= 1;
}

RateBucket::Clock::time_point RateBucket::ready_at(double burst, double rate,
                                                   Clock::time_point now) const {
    const double tokens = tokens_at(burst, rate, now);
    if (tokens >= 1) return now;
    return now + std::chrono::duration_cast<Clock::duration>(
                     std::chrono::duration<double>((1 - tokens) / rate));
}

std::uint64_t RateBucket::take_summary(double burst, double rate, Clock::time_point now) {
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

PeerTable::Clock::time_point PeerTable::token_check_at(const std::string& address,
                                                       Clock::time_point now) const {
    const auto it = peers_.find(address);
    if (it == peers_.end())
        return guesses_.ready_at(limits_.guess_burst, limits_.guesses_per_second, now);
    const Peer& p = it->second;
    if (now < p.trusted_until) return p.next_token_check;
    return std::max(p.next_token_check,
                    guesses_.ready_at(limits_.guess_burst, limits_.guesses_per_second, now));
}

bool PeerTable::token_failed(const std::string& address, Clock::time_point now) {
    guesses_.charge(limits_.guess_burst, limits_.guesses_per_second, now);
    Peer& p = peers_[address];
    p.failures = std::min(p.failures + 1, 30u);  // 2^30 * anything is past any cap
    auto delay = limits_.backoff_initial * (std::int64_t{1} << (p.failures - 1));
    delay = std::min(delay, limits_.backoff_max);
    p.next_token_check = now + delay;
    p.last_failure = now;
    const bool ran_out =
        !guesses_reported_ &&
        guesses_.ready_at(limits_.guess_burst, limits_.guesses_per_second, now) > now;
    guesses_reported_ |= ran_out;
    return ran_out;
}

void PeerTable::token_accepted(const std::string& address, Clock::time_point now) {
    Peer& p = peers_[address];
    p.failures = 0;
    p.next_token_check = {};
    p.trusted_until = now + limits_.trusted_for;
}

bool PeerTable::log(const std::string& address, const std::string& line, Clock::time_point now,
                    const Log& sink) {
    const PeerLimits& l = limits_;
    Peer& p = peers_[address];
    if (!p.lines.take(l.log_burst, l.log_per_second, now)) return false;
    if (!all_lines_.take(l.log_burst_all, l.log_per_second_all, now)) return false;
    summarise(address, p.lines.take_summary(l.log_burst, l.log_per_second, now), now, sink);
    sink(line);
    return true;
}

void PeerTable::summarise(const std::string& address, std::uint64_t suppressed,
                          Clock::time_point now, const Log& sink) {
    if (suppressed == 0) return;
    if (all_lines_.spend(limits_.log_burst_all, limits_.log_per_second_all, now))
        report(suppressed, address, sink);
    else
        all_lines_.count_suppressed(suppressed);  // said in the one all-peers line instead
}

void PeerTable::sweep(Clock::time_point now, const Log& sink) {
    const PeerLimits& l = limits_;
    for (auto it = peers_.begin(); it != peers_.end();) {
        Peer& p = it->second;
        summarise(it->first, p.lines.take_summary(l.log_burst, l.log_per_second, now), now, sink);
        if (p.failures > 0 && now - p.last_failure > l.backoff_forget) {
            p.failures = 0;
            p.next_token_check = {};
        }
        const bool idle = p.failures == 0 && p.lines.idle(l.log_burst) && now >= p.trusted_until;
        it = idle ? peers_.erase(it) : std::next(it);
    }
    if (guesses_.full(l.guess_burst, l.guesses_per_second, now)) guesses_reported_ = false;
    // Outside the budget, so that a flood which keeps it empty is still reported; one line a
    // sweep at most.
    report(all_lines_.take_suppressed(), "all peers", sink);
}

}  // namespace volpaint::protocol
