#pragma once
// How a classified material looks: the part of a material that the trainer, the wire and the
// renderer all share.
#include <array>
#include <cstdint>
#include <string>

namespace volpaint {

struct MaterialStyle {
    std::string name = "material";
    std::array<float, 3> colour{1.0f, 0.6f, 0.7f};  // linear RGB in [0, 1]
    float opacity = 1.0f;                           // scales the network's probability
    bool operator==(const MaterialStyle&) const = default;
};

}  // namespace volpaint
