#pragma once
#include <cstdint>
#include <vector>

#include "common/classify/plan.h"

namespace volpaint::detail {

// Runs along y at a fixed (x, z), for slices normal to x: each source is gathered from its
// strided voxels into a column buffer, then the same kernel evaluates the column.
class ColumnWorkspace {
  public:
    ColumnWorkspace(const Plan& plan, const Volume& volume)
        : plan_(plan), volume_(volume), columns_(plan.sources.size()), inputs_(columns_.size()) {
        for (auto& c : columns_) c.resize(volume.dims().y);
        b1_.resize(plan.hidden_padded);
    }

    void classify(std::int64_t x, std::int64_t z, float* out, Kernel kernel);

  private:
    const float* gather(std::size_t s, std::int64_t x, std::int64_t z);

    const Plan& plan_;
    const Volume& volume_;
    std::vector<std::vector<float>> columns_;
    std::vector<const float*> inputs_;
    std::vector<float> b1_;
};

}  // namespace volpaint::detail
