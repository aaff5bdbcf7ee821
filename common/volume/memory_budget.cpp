#include "common/volume/memory_budget.h"

#include <unistd.h>

namespace volpaint {

std::uint64_t default_memory_budget() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page_size = ::sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || page_size <= 0) return std::uint64_t{2} << 30;
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size) / 4;
}

std::uint64_t memory_budget_of(const LoadOptions& options) {
    return options.memory_budget ? options.memory_budget : default_memory_budget();
}

std::string memory_budget_line(const LoadOptions& options) {
    return "memory budget: " + std::to_string(memory_budget_of(options) >> 20) + " MiB (" +
           (options.memory_budget ? "--memory-budget" : "default") + ")";
}

}  // namespace volpaint
