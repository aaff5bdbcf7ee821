#pragma once
// A small, fully specified generator: the same seed gives the same numbers on every platform and
// standard library (std:: distributions do not promise that), so training is deterministic.
#include <cmath>
#include <cstdint>

namespace volpaint {

class SplitMix64 {
  public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1) with 24 random bits.
    float unit() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }
    float uniform(float lo, float hi) { return lo + (hi - lo) * unit(); }
    // Uniform integer in [0, n).
    std::uint64_t below(std::uint64_t n) { return n ? next() % n : 0; }
    // Standard normal by Box-Muller.
    float normal() {
        const float u1 = 1.0f - unit();  // (0, 1]
        const float u2 = unit();
        return std::sqrt(-2.0f * std::log(u1)) * std::cos(6.2831853f * u2);
    }

  private:
    std::uint64_t state_;
};

}  // namespace volpaint
