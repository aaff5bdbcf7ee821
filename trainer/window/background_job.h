#pragma once
// Long work (opening a volume, exporting) on a worker thread, so that the window keeps drawing
// frames; the UI polls it each frame for a progress bar and may ask it to stop.
//
//   running --finished--> Done       (on_ui_thread, if any, is then run by the UI)
//      |    --threw-----> Failed     (message: the exception's text)
//      +--cancel()--> stopping --progress() throws JobCancelled--> Cancelled
//
// The work reports through JobProgress::report, which is also where a cancel lands: the work
// unwinds from there, so a file half written is left out (AtomicFileWriter) and nothing else
// changed. The worker runs at a lower priority than the UI, and so do the threads it starts.
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace volpaint {

struct JobCancelled : std::runtime_error {
    JobCancelled() : std::runtime_error("cancelled") {}
};

class JobProgress {
  public:
    // `step` is done to `fraction` (0..1). Throws JobCancelled once cancel() was asked.
    void report(const std::string& step, double fraction);
    void cancel() { cancel_requested_ = true; }
    bool cancel_requested() const { return cancel_requested_; }

    struct Snapshot {
        std::string step;
        double fraction = 0;
    };
    Snapshot snapshot() const;

  private:
    mutable std::mutex mutex_;
    Snapshot current_;
    std::atomic<bool> cancel_requested_ = false;
};

struct JobOutcome {
    enum class Kind { Done, Cancelled, Failed };
    Kind kind = Kind::Done;
    std::string message;                 // for the panel: what was done, or why not
    std::function<void()> on_ui_thread;  // Done only: e.g. put a loaded engine in place
};

class BackgroundJob {
  public:
    // What the work returns on success: its message and what the UI thread does with it.
    struct Result {
        std::string message;
        std::function<void()> on_ui_thread = {};
    };
    using Work = std::function<Result(JobProgress&)>;

    // Starts `work` at once on its own thread; `title` names it in the progress window.
    BackgroundJob(std::string title, Work work);
    // Asks the work to stop and waits for it: a window closed mid-export leaves no half file.
    ~BackgroundJob();
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    const std::string& title() const { return title_; }
    JobProgress::Snapshot progress() const { return progress_.snapshot(); }
    double seconds() const;
    void cancel() { progress_.cancel(); }
    bool cancelling() const { return progress_.cancel_requested(); }
    // The outcome once the work has ended (the thread is joined then); otherwise nothing.
    std::optional<JobOutcome> poll();

  private:
    void run(const Work& work);

    std::string title_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    JobProgress progress_;
    std::atomic<bool> finished_ = false;
    JobOutcome outcome_;  // written by the worker before finished_, read after
    std::thread thread_;  // last: started once everything above exists
};

}  // namespace volpaint
