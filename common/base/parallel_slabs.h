#pragma once
// Splits [0, n) into one contiguous slab per thread and runs f(begin, end) on each, the calling
// thread taking the first: how whole-volume passes (classification, packing baked textures)
// use every core, with each thread's memory contiguous along z.
#include <algorithm>
#include <cstdint>
#include <thread>
#include <vector>

namespace volpaint {

// threads <= 0: one per hardware thread. Never more threads than items.
template <typename F>
void for_each_slab(std::int64_t n, int threads, const F& f) {
    if (threads <= 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    threads = static_cast<int>(std::clamp<std::int64_t>(n, 1, threads));
    const std::int64_t slab = (n + threads - 1) / threads;
    std::vector<std::jthread> pool;
    for (std::int64_t begin = slab; begin < n; begin += slab)
        pool.emplace_back([&f, begin, end = std::min(n, begin + slab)] { f(begin, end); });
    f(0, std::min(n, slab));
}

}  // namespace volpaint
