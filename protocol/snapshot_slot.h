#pragma once
// One immutable snapshot shared between a publishing thread and the server thread: store()
// swaps the pointer, load() copies it. The lock guards only that pointer copy (nanoseconds),
// never any I/O, so a publisher cannot be held up by the network. (A mutex rather than
// std::atomic<std::shared_ptr>: libstdc++ 12's lock-bit implementation is invisible to
// ThreadSanitizer, which then reports races that are not there.)
#include <memory>
#include <mutex>

namespace volpaint::protocol {

template <typename T>
class SnapshotSlot {
  public:
    std::shared_ptr<const T> load() const {
        std::lock_guard lock(mutex_);
        return value_;
    }
    // The old snapshot goes with the parameter, after the lock is released.
    void store(std::shared_ptr<const T> value) {
        std::lock_guard lock(mutex_);
        value_.swap(value);
    }

  private:
    mutable std::mutex mutex_;
    std::shared_ptr<const T> value_;
};

}  // namespace volpaint::protocol
