#include "renderer/band_network.h"

#include <stdexcept>

namespace volpaint {

WeightSet make_band_network(const FeatureSpec& spec, float lo, float hi, int hidden,
                            std::uint32_t material_id, std::uint64_t version) {
    if (hidden < 2) throw std::invalid_argument("band network needs at least 2 hidden units");
    if (!(hi > lo)) throw std::invalid_argument("band network needs lo < hi");
    WeightSet w;
    w.material_id = material_id;
    w.version = version;
    w.inputs = spec.input_count();
    w.hidden = hidden;
    w.w1.assign(std::size_t(w.inputs) * hidden, 0.0f);
    w.b1.assign(hidden, 0.0f);
    w.w2.assign(hidden, 0.0f);
    // Which inputs are values (the voxel's own and its neighbours', all channels).
    std::vector<bool> is_value;
    for (const FeatureInput& in : spec.inputs()) is_value.push_back(in.kind == InputKind::Tap);
    int values = 0;
    for (bool v : is_value) values += v;
    if (values == 0) throw std::invalid_argument("band network needs value or neighbour inputs");
    const float sharp = 8.0f / (hi - lo);  // the band's edges span about an eighth of its width
    for (int i = 0; i < w.inputs; ++i) {
        if (!is_value[i]) continue;
        w.w1[i] = sharp / values;              // h0 = sig(sharp * (mean - lo))
        w.w1[w.inputs + i] = -sharp / values;  // h1 = sig(sharp * (hi - mean))
    }
    w.b1[0] = -sharp * lo;
    w.b1[1] = sharp * hi;
    // Both units on: 16 * 2 - 24 = 8 (p = 0.9997); one on: -8 (p = 0.0003), so no haze.
    w.w2[0] = w.w2[1] = 16.0f;
    w.b2 = -24.0f;
    for (int h = 2; h < hidden; ++h) {
        for (int i = 0; i < w.inputs; ++i)
            w.w1[std::size_t(h) * w.inputs + i] = 0.001f * float(((h * 31 + i * 17) % 13) - 6);
        w.b1[h] = 0.1f * float(h % 5 - 2);
        w.w2[h] = 0.01f * float(h % 3 - 1);
    }
    return w;
}

}  // namespace volpaint
