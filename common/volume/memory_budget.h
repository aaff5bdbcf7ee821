#pragma once
// The memory a volume read in pieces may keep resident: the brick cache's budget, and the size
// above which a compressed volume that cannot be read in pieces is refused rather than inflated.
#include <cstdint>
#include <string>

#include "common/volume/volume_io.h"

namespace volpaint {

// A quarter of physical memory: the default budget. A quarter, not the half load_volume may
// take, so the cache, the renderer's textures and a classification's workspace fit together.
std::uint64_t default_memory_budget();

// options.memory_budget, or the default when it is 0.
std::uint64_t memory_budget_of(const LoadOptions& options);

// "memory budget: 2048 MiB (default)" / "(--memory-budget)": the line a program prints at start.
std::string memory_budget_line(const LoadOptions& options);

}  // namespace volpaint
