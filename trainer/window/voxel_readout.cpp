#include "trainer/window/voxel_readout.h"

#include <cstdio>
#include <vector>

#include "common/features/features.h"
#include "common/volume/orientation.h"
#include "trainer/engine/engine.h"

namespace volpaint {

namespace {
std::string formatted(const char* format, auto... values) {
    char text[128];
    std::snprintf(text, sizeof text, format, values...);
    return text;
}

std::string value_text(const Volume& v, std::int64_t x, std::int64_t y, std::int64_t z) {
    if (v.channels() == 1) return formatted("%.6g", double(v.at(x, y, z)));
    return formatted("%.6g,%.6g,%.6g", double(v.at(x, y, z, 0)), double(v.at(x, y, z, 1)),
                     double(v.at(x, y, z, 2)));
}
}  // namespace

std::string voxel_readout(const Engine& engine, const std::array<std::int64_t, 3>& voxel) {
    const Volume& v = engine.volume();
    const auto [x, y, z] = voxel;
    const auto world =
        world_of(voxel_to_world(v.orientation, v.spacing()), double(x), double(y), double(z));
    std::string line = formatted("voxel %lld,%lld,%lld  world %.1f,%.1f,%.1f mm  value ",
                                 static_cast<long long>(x), static_cast<long long>(y),
                                 static_cast<long long>(z), world[0], world[1], world[2]) +
                       value_text(v, x, y, z);
    const auto inputs = engine.spec().inputs();
    std::vector<float> features(inputs.size());
    for (const PaintedMaterial& m : engine.materials()) {
        line += "  " + m.style.name + " ";
        if (m.weights) extract_features(v, inputs, x, y, z, features, m.weights->box);
        line += m.weights && m.weights->inputs == int(features.size())
                    ? formatted("%.2f", double(m.weights->evaluate(features)))
                    : std::string("-");
    }
    return line;
}

}  // namespace volpaint
