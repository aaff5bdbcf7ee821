#include "trainer/batch/progress_reporter.h"

#include <unistd.h>

#include <algorithm>
#include <string>

#include "common/base/whole_line.h"

namespace volpaint {

namespace {

// The server's log shares the terminal or file: each piece goes out whole (whole_line.h).
template <typename... Args>
std::string formatted(const char* format, Args... args) {
    char text[512];
    std::snprintf(text, sizeof text, format, args...);
    return text;
}

constexpr double kQuietSeconds = 1.0;      // steps shorter than this print nothing
constexpr double kBarRedrawSeconds = 0.1;  // a terminal bar moves smoothly at ten frames a second
constexpr double kLineIntervalSeconds = 1.0;  // a log gets one line a second, not hundreds
constexpr int kBarWidth = 30;

}  // namespace

ProgressOutput ProgressOutput::standard_output() {
    return ProgressOutput{.file = stdout, .terminal = ::isatty(STDOUT_FILENO) == 1};
}

ProgressStep::ProgressStep(std::string what, ProgressOutput output)
    : what_(std::move(what)), output_(std::move(output)) {
    start_ = last_shown_ = output_.now();
}

ProgressStep::~ProgressStep() {
    const double elapsed = seconds_since(start_);
    if (elapsed < kQuietSeconds && !shown_) return;
    if (output_.terminal) {
        draw_bar(1.0, elapsed);
        write_at_once(output_.file, "\n");
    } else {
        write_whole_line(output_.file, formatted("%s: done in %.1f s", what_.c_str(), elapsed));
    }
}

double ProgressStep::seconds_since(ProgressOutput::Clock::time_point t) const {
    return std::chrono::duration<double>(output_.now() - t).count();
}

void ProgressStep::update(double fraction) {
    fraction_ = std::clamp(fraction, 0.0, 1.0);
    const double elapsed = seconds_since(start_);
    if (elapsed < kQuietSeconds) return;
    const double interval = output_.terminal ? kBarRedrawSeconds : kLineIntervalSeconds;
    if (shown_ && seconds_since(last_shown_) < interval) return;
    if (output_.terminal)
        draw_bar(fraction_, elapsed);
    else
        print_line(fraction_, elapsed);
    last_shown_ = output_.now();
    shown_ = true;
}

void ProgressStep::make_room() {
    if (!bar_open_) return;
    write_at_once(output_.file, "\r\033[K");  // back to the line's start, erase to its end
    bar_open_ = false;
    // Drawn again at the next update, whatever the redraw interval says.
    last_shown_ = start_;
}

void ProgressStep::draw_bar(double fraction, double elapsed) {
    const int filled = static_cast<int>(fraction * kBarWidth + 0.5);
    const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                            std::string(static_cast<std::size_t>(kBarWidth - filled), '.');
    write_at_once(output_.file, formatted("\r\033[K%s [%s] %3.0f%% %.1f s", what_.c_str(),
                                          bar.c_str(), fraction * 100, elapsed));
    bar_open_ = true;
}

void ProgressStep::print_line(double fraction, double elapsed) {
    write_whole_line(output_.file,
                     formatted("%s: %.0f%% (%.1f s)", what_.c_str(), fraction * 100, elapsed));
}

NamedProgress::NamedProgress(std::string prefix, ProgressOutput output)
    : prefix_(std::move(prefix)), output_(std::move(output)) {}

void NamedProgress::operator()(const std::string& name, double fraction) {
    if (!step_ || name != name_) {
        step_.reset();  // finishes the previous name's line first
        step_.emplace(prefix_ + " " + name, output_);
        name_ = name;
    }
    step_->update(fraction);
    if (fraction >= 1.0) step_.reset();
}

}  // namespace volpaint
