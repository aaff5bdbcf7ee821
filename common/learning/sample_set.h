#pragma once
// Training samples: raw feature rows (FeatureSpec order) of painted voxels, their paint, and the
// stroke that painted each, so validation can hold out whole strokes rather than voxels that
// share a disk with training voxels.
#include <cstdint>
#include <span>
#include <vector>

namespace volpaint {

struct SampleSet {
    int inputs = 0;
    std::vector<float> features;       // size() x inputs, row-major, raw units
    std::vector<std::uint8_t> labels;  // 1 = material, 0 = background
    std::vector<std::int32_t> groups;  // the stroke (or any grouping) each sample came from

    explicit SampleSet(int input_count = 0) : inputs(input_count) {}
    std::size_t size() const { return labels.size(); }
    std::span<const float> row(std::size_t i) const {
        return {features.data() + i * inputs, static_cast<std::size_t>(inputs)};
    }
    void add(std::span<const float> raw, bool material, std::int32_t group = 0);
    std::size_t material_count() const;
    std::size_t background_count() const { return size() - material_count(); }
    // The samples whose group satisfies keep(group).
    template <class Predicate>
    SampleSet filtered(Predicate keep) const {
        SampleSet out(inputs);
        for (std::size_t i = 0; i < size(); ++i)
            if (keep(groups[i])) out.add(row(i), labels[i] != 0, groups[i]);
        return out;
    }
};

}  // namespace volpaint
