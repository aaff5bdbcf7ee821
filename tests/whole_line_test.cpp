// The trainer's server log and its progress lines share one terminal or file: written from two
// threads through two FILE streams onto one file, every line arrives whole.
#include "common/base/whole_line.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "scratch_dir.h"
#include "trainer/batch/progress_reporter.h"

namespace volpaint {
namespace {

TEST(WholeLine, ServerLinesAndProgressLinesNeverInterleave) {
    const auto path = volpaint::testing::scratch_dir() / "shared.log";
    std::FILE* server_log = std::fopen(path.c_str(), "a");
    std::FILE* progress_out = std::fopen(path.c_str(), "a");
    ASSERT_TRUE(server_log && progress_out);
    const std::string server_line = "protocol server: " + std::string(300, 's');
    constexpr int kLines = 2000;
    std::thread server([&] {
        for (int i = 0; i < kLines; ++i) write_whole_line(server_log, server_line);
    });
    std::thread progress([&] {
        ProgressOutput::Clock::time_point now{};
        ProgressOutput output{.file = progress_out, .terminal = false, .now = [&] { return now; }};
        ProgressStep step(std::string(200, 'p'), output);
        for (int i = 0; i < kLines; ++i) {
            now += std::chrono::milliseconds(1100);  // past the one-line-a-second interval
            step.update(double(i) / kLines);
        }
    });
    server.join();
    progress.join();
    std::fclose(server_log);
    std::fclose(progress_out);

    std::ifstream in(path);
    int server_lines = 0, progress_lines = 0;
    for (std::string line; std::getline(in, line);) {
        if (line == server_line) {
            ++server_lines;
        } else {
            EXPECT_EQ(line.rfind(std::string(200, 'p') + ": ", 0), 0u) << line.substr(0, 400);
            EXPECT_EQ(line.find("protocol"), std::string::npos) << line.substr(0, 400);
            EXPECT_LT(line.size(), 240u) << line.substr(0, 400);
            ++progress_lines;
        }
    }
    EXPECT_EQ(server_lines, kLines);
    EXPECT_EQ(progress_lines, kLines + 1);  // and "done in"
}

}  // namespace
}  // namespace volpaint
