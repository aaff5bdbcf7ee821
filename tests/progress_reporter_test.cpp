// Headless progress: silent for steps under a second, plain lines for logs, a bar on a terminal.
// The clock is the test's own, so nothing here waits or depends on the machine's speed.
#include "trainer/batch/progress_reporter.h"

#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

namespace volpaint {
namespace {

using Clock = ProgressOutput::Clock;

// An in-memory FILE* and a hand-moved clock.
class Captured {
  public:
    Captured() : file_(open_memstream(&buffer_, &size_)) {}
    ~Captured() {
        std::fclose(file_);
        std::free(buffer_);
    }
    ProgressOutput output(bool terminal) {
        return {.file = file_, .terminal = terminal, .now = [this] { return now_; }};
    }
    void advance(double seconds) {
        now_ += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    }
    std::string text() {
        std::fflush(file_);
        return std::string(buffer_, size_);
    }

  private:
    char* buffer_ = nullptr;
    std::size_t size_ = 0;
    std::FILE* file_;
    Clock::time_point now_{};
};

TEST(ProgressStep, AStepUnderASecondPrintsNothing) {
    Captured c;
    {
        ProgressStep step("painting", c.output(false));
        for (int i = 1; i <= 9; ++i) {
            c.advance(0.1);
            step.update(i / 10.0);
        }
    }
    EXPECT_EQ(c.text(), "");
}

TEST(ProgressStep, PlainLinesAtMostOneASecondThenDone) {
    Captured c;
    {
        ProgressStep step("training brain", c.output(false));
        for (int i = 1; i <= 30; ++i) {  // 3 s in steps of 0.1 s
            c.advance(0.1);
            step.update(i / 30.0);
        }
    }
    const std::string text = c.text();
    EXPECT_NE(text.find("training brain: 33% (1.0 s)\n"), std::string::npos) << text;
    EXPECT_NE(text.find("training brain: 67% (2.0 s)\n"), std::string::npos) << text;
    EXPECT_NE(text.find("training brain: done in 3.0 s\n"), std::string::npos) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4) << text;  // 1.0, 2.0, 3.0 s, done
    EXPECT_EQ(text.find('\r'), std::string::npos) << text;
}

TEST(ProgressStep, TerminalGetsOneBarRedrawnInPlace) {
    Captured c;
    {
        ProgressStep step("exporting p.nii.gz", c.output(true));
        c.advance(1.5);
        step.update(0.5);
        c.advance(0.5);
        step.update(1.0);
    }
    const std::string text = c.text();
    EXPECT_NE(text.find("\r\033[Kexporting p.nii.gz [###############...............]  50% 1.5 s"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("100% 2.0 s\n"), std::string::npos) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;  // the bar ends its line once
}

TEST(ProgressStep, MakeRoomClearsTheBarBeforeOtherOutput) {
    Captured c;
    ProgressStep step("training", c.output(true));
    c.advance(1.2);
    step.update(0.4);
    step.make_room();
    const std::string text = c.text();
    EXPECT_EQ(text.substr(text.size() - 4), "\r\033[K") << text;
}

TEST(NamedProgress, EachFileIsItsOwnStep) {
    Captured c;
    NamedProgress exporting("exporting", c.output(false));
    exporting("a.nii.gz", 0.0);
    c.advance(1.5);
    exporting("a.nii.gz", 1.0);  // ends a's step: its line comes before whatever a prints next
    EXPECT_NE(c.text().find("exporting a.nii.gz: done in 1.5 s\n"), std::string::npos) << c.text();
    exporting("b.nii.gz", 0.0);
    c.advance(0.2);
    exporting("b.nii.gz", 1.0);  // quick: nothing
    EXPECT_EQ(c.text().find("b.nii.gz"), std::string::npos) << c.text();
}

}  // namespace
}  // namespace volpaint
