#pragma once
// What a renderer's log says about a trainer it cannot stay connected to: each new reason once;
// when the same reason comes back, one line saying it keeps retrying, then at most one summary a
// minute. A trainer whose scene is refused on every connection otherwise fills the log with the
// same line at every reconnect.
#include <chrono>
#include <cstdint>
#include <string>

namespace volpaint {

class FailureReport {
  public:
    using Clock = std::chrono::steady_clock;

    // `server` names the trainer in the lines this report writes itself ("trainer HOST:PORT").
    explicit FailureReport(std::string server,
                           std::chrono::seconds summary_every = std::chrono::seconds(60));

    // The connection failed for `reason` (which names the server): the line to log, or "".
    std::string failed(const std::string& reason, Clock::time_point now);
    // A connection stayed up: the next failure is news again, whatever its reason.
    void recovered();
    // The summary of repeats not yet reported, once summary_every has passed; else "".
    std::string due(Clock::time_point now);

  private:
    std::string server_;
    Clock::duration summary_every_;
    std::string last_reason_;
    bool said_retrying_ = false;
    std::uint64_t unreported_ = 0;
    Clock::time_point last_summary_{};
};

}  // namespace volpaint
