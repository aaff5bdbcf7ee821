// What the renderer's log says about a trainer that keeps failing: the reason once, that it
// keeps retrying once, then a summary a minute; a good connection makes the next failure news.
// The clock is the test's own.
#include "renderer/failure_report.h"

#include <gtest/gtest.h>

namespace volpaint {
namespace {

using namespace std::chrono_literals;

TEST(FailureReport, TheSameFailureIsSaidOnceThenSummarisedOnceAMinute) {
    FailureReport report("trainer 127.0.0.1:1", 60s);
    const FailureReport::Clock::time_point t0{};
    const std::string why = "server 127.0.0.1:1: SCENE refused";
    EXPECT_EQ(report.failed(why, t0), why);
    EXPECT_NE(report.failed(why, t0 + 1s).find("retrying with back-off"), std::string::npos);
    int lines = 0;
    for (int s = 2; s < 60; ++s) lines += !report.failed(why, t0 + std::chrono::seconds(s)).empty();
    EXPECT_EQ(lines, 0);
    const std::string summary = report.due(t0 + 61s);
    EXPECT_NE(summary.find("58 more failures in 60 s"), std::string::npos) << summary;
    EXPECT_NE(summary.find(why), std::string::npos) << summary;
    EXPECT_EQ(report.due(t0 + 62s), "");  // nothing new since

    const std::string other = "server 127.0.0.1:1: connection refused";
    EXPECT_EQ(report.failed(other, t0 + 63s), other);  // a new reason is news at once
    report.recovered();
    EXPECT_EQ(report.failed(other, t0 + 64s), other);  // so is any, after a good connection
}

}  // namespace
}  // namespace volpaint
