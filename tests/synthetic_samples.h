#pragma once
// Small synthetic volumes and the samples painted on them, shared by the training tests.
#include <functional>

#include "common/base/random.h"
#include "common/features/features.h"
#include "common/learning/network_trainer.h"
#include "common/learning/sample_set.h"
#include "common/volume/volume.h"

namespace volpaint::testing {

// A cube whose voxels are f(x, y, z).
inline Volume make_volume(std::int64_t n, const std::function<float(int, int, int)>& f,
                          Dims dims = {}) {
    if (dims.count() == 0) dims = {n, n, n};
    Volume v(dims, 1);
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) v.at(x, y, z) = f(x, y, z);
    return v;
}

// Samples at every stride-th voxel, labelled by truth(x, y, z).
inline SampleSet sample_lattice(const Volume& v, const FeatureSpec& spec,
                                const std::function<bool(int, int, int)>& truth, int stride = 2) {
    SampleSet s(spec.input_count());
    std::vector<float> row(spec.input_count());
    const Dims& d = v.dims();
    for (int z = 0; z < d.z; z += stride)
        for (int y = 0; y < d.y; y += stride)
            for (int x = 0; x < d.x; x += stride) {
                extract_features(v, spec, x, y, z, row);
                s.add(row, truth(x, y, z), static_cast<std::int32_t>(z));
            }
    return s;
}

inline void train_steps(NetworkTrainer& t, int steps) {
    for (int i = 0; i < steps; ++i) t.step();
}

}  // namespace volpaint::testing
