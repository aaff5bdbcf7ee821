#pragma once
// What PlaneLoader and PlaneClassifier share: one slot per slicer whose `queued` request the
// worker takes (a newer request replaces an older one not yet taken).
#include <array>
#include <cstddef>

namespace volpaint {

// The first slot with a request queued, or null.
template <typename Slot, std::size_t N>
Slot* first_queued(std::array<Slot, N>& slots) {
    for (Slot& s : slots)
        if (s.queued) return &s;
    return nullptr;
}

// Nothing queued and nothing being worked on.
template <typename Slot, std::size_t N>
bool idle(std::array<Slot, N>& slots, int busy) {
    return busy == 0 && first_queued(slots) == nullptr;
}

}  // namespace volpaint
