#pragma once
// Memory for the bricks of a cache: slots of one size carved from large slabs that the kernel
// may back with 2 MiB pages (transparent huge pages, asked for with madvise), and reused when a
// brick is dropped. A fresh 512 KiB brick from the allocator costs 128 page faults on first
// touch, and in a virtual machine those faults were most of the time of reading a plane of a
// 2048^3 volume (docs/large-volumes.md); a slot reused costs none, a new slab one per 2 MiB.
#include <cstddef>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

namespace volpaint {

class BrickMemory;

// `bytes` of one slot, uninitialised; the slot goes back to its pool with the last owner.
class BrickSlot {
  public:
    BrickSlot(std::shared_ptr<BrickMemory> pool, std::span<std::byte> bytes)
        : pool_(std::move(pool)), bytes_(bytes) {}
    ~BrickSlot();
    BrickSlot(const BrickSlot&) = delete;
    BrickSlot& operator=(const BrickSlot&) = delete;
    std::span<std::byte> bytes() const { return bytes_; }
    std::size_t size() const { return bytes_.size(); }

  private:
    std::shared_ptr<BrickMemory> pool_;
    std::span<std::byte> bytes_;
};

class BrickMemory : public std::enable_shared_from_this<BrickMemory> {
    struct Key {};  // only make() constructs: slots keep the pool alive, so it is shared

  public:
    static std::shared_ptr<BrickMemory> make(std::size_t slot_bytes) {
        return std::make_shared<BrickMemory>(Key{}, slot_bytes);
    }
    BrickMemory(Key, std::size_t slot_bytes);
    ~BrickMemory();
    BrickMemory(const BrickMemory&) = delete;
    BrickMemory& operator=(const BrickMemory&) = delete;

    // A slot of `bytes` (at most slot_bytes).
    std::shared_ptr<BrickSlot> take(std::size_t bytes);
    std::size_t slot_bytes() const { return slot_bytes_; }
    std::size_t slabs() const;

  private:
    friend class BrickSlot;
    void give_back(std::byte* slot);

    struct Slab {
        std::byte* base = nullptr;
        std::size_t bytes = 0;
    };
    std::size_t slot_bytes_;
    std::size_t slab_bytes_;
    mutable std::mutex mutex_;
    std::vector<Slab> slabs_;       // unmapped by the destructor
    std::vector<std::byte*> free_;  // slots not in use
};

}  // namespace volpaint
