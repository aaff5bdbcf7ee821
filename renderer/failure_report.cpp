#include "renderer/failure_report.h"

#include <utility>

namespace volpaint {

FailureReport::FailureReport(std::string server, std::chrono::seconds summary_every)
    : server_(std::move(server)), summary_every_(summary_every) {}

std::string FailureReport::failed(const std::string& reason, Clock::time_point now) {
    if (reason != last_reason_) {
        last_reason_ = reason;
        said_retrying_ = false;
        unreported_ = 0;
        return reason;
    }
    if (!said_retrying_) {
        said_retrying_ = true;
        last_summary_ = now;
        return server_ +
               ": the same failure again; retrying with back-off, and saying so at "
               "most once a minute";
    }
    ++unreported_;
    return due(now);
}

void FailureReport::recovered() {
    last_reason_.clear();
    said_retrying_ = false;
    unreported_ = 0;
}

std::string FailureReport::due(Clock::time_point now) {
    if (unreported_ == 0 || now - last_summary_ < summary_every_) return {};
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(now - last_summary_);
    last_summary_ = now;
    return server_ + ": still retrying: " + std::to_string(std::exchange(unreported_, 0)) +
           " more failures in " + std::to_string(seconds.count()) + " s, the last: " + last_reason_;
}

}  // namespace volpaint
