#include "common/volume/brick_memory.h"

#include <sys/mman.h>

#include <algorithm>
#include <new>
#include <stdexcept>

namespace volpaint {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kSlabBytes = std::size_t(32) << 20;
}  // namespace

BrickSlot::~BrickSlot() {
    pool_->give_back(bytes_.data());
}

BrickMemory::BrickMemory(Key, std::size_t slot_bytes)
    : slot_bytes_(std::max<std::size_t>(slot_bytes, 64)),
      slab_bytes_(std::max(kSlabBytes, (slot_bytes_ + kHugePage - 1) / kHugePage * kHugePage)) {}

BrickMemory::~BrickMemory() {
    for (const Slab& s : slabs_) munmap(s.base, s.bytes);
}

std::size_t BrickMemory::slabs() const {
    const std::lock_guard lock(mutex_);
    return slabs_.size();
}

std::shared_ptr<BrickSlot> BrickMemory::take(std::size_t bytes) {
    if (bytes > slot_bytes_) throw std::invalid_argument("BrickMemory: brick larger than a slot");
    std::byte* slot = nullptr;
    {
        const std::lock_guard lock(mutex_);
        if (free_.empty()) {
            void* base = mmap(nullptr, slab_bytes_, PROT_READ | PROT_WRITE,
                              MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
            if (base == MAP_FAILED) throw std::bad_alloc();
            madvise(base, slab_bytes_, MADV_HUGEPAGE);  // a hint: refused where THP is off
            slabs_.push_back({static_cast<std::byte*>(base), slab_bytes_});
            for (std::size_t at = 0; at + slot_bytes_ <= slab_bytes_; at += slot_bytes_)
                free_.push_back(static_cast<std::byte*>(base) + at);
            std::reverse(free_.begin(), free_.end());  // slots in address order
        }
        slot = free_.back();
        free_.pop_back();
    }
    return std::make_shared<BrickSlot>(shared_from_this(), std::span<std::byte>(slot, bytes));
}

void BrickMemory::give_back(std::byte* slot) {
    const std::lock_guard lock(mutex_);
    free_.push_back(slot);
}

}  // namespace volpaint
