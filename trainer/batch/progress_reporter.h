#pragma once
// Progress of a headless run's long steps (painting, training, export). A step that ends within
// a second prints nothing, so short runs and tests read as before; a longer one shows a bar
// redrawn in place when the output is a terminal, and plain lines (at most one a second, then
// "done in") otherwise, so logs and scripts that read the output see whole lines.
#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace volpaint {

struct ProgressOutput {
    using Clock = std::chrono::steady_clock;
    std::FILE* file = stdout;
    bool terminal = false;  // a bar redrawn with '\r'; otherwise plain lines
    std::function<Clock::time_point()> now = Clock::now;  // tests drive their own clock

    // stdout, as a terminal when isatty says it is one.
    static ProgressOutput standard_output();
};

class ProgressStep {
  public:
    explicit ProgressStep(std::string what,
                          ProgressOutput output = ProgressOutput::standard_output());
    // Completes the bar, or prints "done in", when the step took a second or more.
    ~ProgressStep();
    ProgressStep(const ProgressStep&) = delete;
    ProgressStep& operator=(const ProgressStep&) = delete;

    // `fraction` of the step is done (clamped to 0..1).
    void update(double fraction);
    // Call before printing a line of one's own: on a terminal the bar's line is cleared (the next
    // update draws it again below that line).
    void make_room();

  private:
    double seconds_since(ProgressOutput::Clock::time_point t) const;
    void draw_bar(double fraction, double elapsed);
    void print_line(double fraction, double elapsed);

    std::string what_;
    ProgressOutput output_;
    ProgressOutput::Clock::time_point start_, last_shown_;
    double fraction_ = 0;
    bool shown_ = false;     // something was printed for this step
    bool bar_open_ = false;  // the terminal's current line holds the bar
};

// One step per name, for work that reports (name, fraction), like an export writing several
// files: a new name ends the previous step, and a fraction of 1 ends the step, so its line is
// complete before the work prints what it wrote.
class NamedProgress {
  public:
    explicit NamedProgress(std::string prefix,
                           ProgressOutput output = ProgressOutput::standard_output());
    void operator()(const std::string& name, double fraction);

  private:
    std::string prefix_, name_;
    ProgressOutput output_;
    std::optional<ProgressStep> step_;
};

}  // namespace volpaint
