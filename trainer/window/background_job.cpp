#include "trainer/window/background_job.h"

#include <sys/resource.h>
#include <unistd.h>

namespace volpaint {

namespace {

// Linux keeps a nice value per thread, and threads inherit their creator's: lowering the
// worker's lowers the classification and compression threads it starts, so on a machine with
// few cores the UI thread still gets its frames.
void lower_this_threads_priority() {
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
}

}  // namespace

void JobProgress::report(const std::string& step, double fraction) {
    {
        std::lock_guard lock(mutex_);
        current_ = {step, fraction < 0 ? 0 : fraction > 1 ? 1 : fraction};
    }
    if (cancel_requested_) throw JobCancelled();
}

JobProgress::Snapshot JobProgress::snapshot() const {
    std::lock_guard lock(mutex_);
    return current_;
}

BackgroundJob::BackgroundJob(std::string title, Work work)
    : title_(std::move(title)), thread_([this, work = std::move(work)] { run(work); }) {}

BackgroundJob::~BackgroundJob() {
    cancel();
    if (thread_.joinable()) thread_.join();
}

void BackgroundJob::run(const Work& work) {
    lower_this_threads_priority();
    try {
        Result r = work(progress_);
        outcome_ = {JobOutcome::Kind::Done, std::move(r.message), std::move(r.on_ui_thread)};
    } catch (const JobCancelled&) {
        // Files a job finished before the cancel are whole and stay; the one it was on is not.
        outcome_ = {JobOutcome::Kind::Cancelled,
                    title_ + ": cancelled during " + progress_.snapshot().step +
                        " (left out; anything finished before it stays)",
                    {}};
    } catch (const std::exception& e) {
        outcome_ = {JobOutcome::Kind::Failed, title_ + ": " + e.what(), {}};
    }
    finished_ = true;
}

double BackgroundJob::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::optional<JobOutcome> BackgroundJob::poll() {
    if (!finished_) return std::nullopt;
    if (thread_.joinable()) thread_.join();
    return outcome_;
}

}  // namespace volpaint
