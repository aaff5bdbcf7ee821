#include "common/paint/paint_layer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/features/features.h"

namespace volpaint {

PaintLayer::PaintLayer(Dims dims)
    : dims_(dims),
      paint_(static_cast<std::size_t>(dims.count()), 0),
      stroke_(static_cast<std::size_t>(dims.count()), -1) {}

std::int64_t PaintLayer::apply(const Stroke& s, std::int32_t stroke_id) {
    if (s.axis < 0 || s.axis > 2) throw std::invalid_argument("paint: stroke axis must be 0..2");
    const std::int64_t extent[3] = {dims_.x, dims_.y, dims_.z};
    const int u = (s.axis + 1) % 3, v = (s.axis + 2) % 3;  // the in-plane axes
    if (s.center[s.axis] < 0 || s.center[s.axis] >= extent[s.axis]) return 0;
    const auto r = static_cast<std::int64_t>(std::floor(s.radius));
    const double r2 = s.radius * s.radius;
    std::int64_t touched = 0;
    std::int64_t p[3];
    p[s.axis] = s.center[s.axis];
    for (std::int64_t a = std::max<std::int64_t>(0, s.center[u] - r);
         a <= std::min(extent[u] - 1, s.center[u] + r); ++a)
        for (std::int64_t b = std::max<std::int64_t>(0, s.center[v] - r);
             b <= std::min(extent[v] - 1, s.center[v] + r); ++b) {
            const double du = double(a - s.center[u]), dv = double(b - s.center[v]);
            if (du * du + dv * dv > r2) continue;
            p[u] = a;
            p[v] = b;
            const std::size_t i = index(p[0], p[1], p[2]);
            paint_[i] = static_cast<std::uint8_t>(s.paint);
            stroke_[i] = s.paint == Paint::None ? -1 : stroke_id;
            ++touched;
        }
    return touched;
}

void PaintLayer::apply_all(const std::vector<Stroke>& strokes) {
    for (std::size_t i = 0; i < strokes.size(); ++i)
        apply(strokes[i], static_cast<std::int32_t>(i));
}

void PaintLayer::clear() {
    std::fill(paint_.begin(), paint_.end(), 0);
    std::fill(stroke_.begin(), stroke_.end(), -1);
}

std::int64_t PaintLayer::count(Paint paint) const {
    return std::count(paint_.begin(), paint_.end(), static_cast<std::uint8_t>(paint));
}

std::vector<std::int64_t> PaintLayer::painted() const {
    // Paint is sparse: skip unpainted runs eight voxels at a time (this scan runs on every stroke).
    std::vector<std::int64_t> out;
    const std::size_t n = paint_.size();
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        std::uint64_t word;
        std::memcpy(&word, paint_.data() + i, 8);
        if (word == 0) continue;
        for (std::size_t k = i; k < i + 8; ++k)
            if (paint_[k] != 0) out.push_back(static_cast<std::int64_t>(k));
    }
    for (; i < n; ++i)
        if (paint_[i] != 0) out.push_back(static_cast<std::int64_t>(i));
    return out;
}

SampleSet extract_samples(const Volume& volume, const FeatureSpec& spec, const PaintLayer& paint) {
    if (!(volume.dims() == paint.dims()))
        throw std::invalid_argument("extract_samples: paint layer and volume differ in size");
    const std::vector<FeatureInput> inputs = spec.inputs();
    SampleSet samples(static_cast<int>(inputs.size()));
    std::vector<float> row(inputs.size());
    const Dims& d = volume.dims();
    for (const std::int64_t i : paint.painted()) {
        const std::int64_t x = i % d.x, y = (i / d.x) % d.y, z = i / (d.x * d.y);
        extract_features(volume, inputs, x, y, z, row);
        samples.add(row, paint.at(x, y, z) == Paint::Material, paint.stroke_at(x, y, z));
    }
    return samples;
}

}  // namespace volpaint
