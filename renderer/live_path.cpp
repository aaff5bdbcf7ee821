#include "renderer/live_path.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace volpaint {

namespace {
double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}
}  // namespace

std::string to_string(LivePath path) {
    switch (path) {
        case LivePath::Shader:
            return "shader";
        case LivePath::Bake:
            return "bake";
        case LivePath::Auto:
            return "auto";
    }
    return "?";
}

LivePath parse_live_path(const std::string& text) {
    for (LivePath p : {LivePath::Shader, LivePath::Bake, LivePath::Auto})
        if (text == to_string(p)) return p;
    throw std::invalid_argument("live path '" + text + "': expected shader, bake or auto");
}

RenderScene with_live_baked(const RenderScene& scene, std::shared_ptr<const WeightSet> weights) {
    RenderScene baked = scene;
    for (Material& m : baked.materials) {
        if (m.kind != MaterialKind::Live) continue;
        m.kind = MaterialKind::Baked;
        m.weights = std::move(weights);
    }
    return baked;
}

void LivePathTrial::frame(double ms) {
    if (decided_) return;
    if (skipped_ < kSkip) {
        ++skipped_;
        return;
    }
    auto& times = current_ == LivePath::Shader ? shader_ms_ : baked_ms_;
    times.push_back(ms);
    if (int(times.size()) < kFrames) return;
    if (current_ == LivePath::Shader) {
        current_ = LivePath::Bake;
        skipped_ = 0;
    } else {
        decide();
    }
}

// The bake that switches to the bake path also builds its program: that one is not counted.
void LivePathTrial::bake(double ms) {
    if (!decided_ && current_ == LivePath::Bake && skipped_ >= kSkip) bake_ms_.push_back(ms);
}

void LivePathTrial::decide() {
    const double bake_cost = median(baked_ms_) + median(bake_ms_);
    current_ = bake_cost < median(shader_ms_) ? LivePath::Bake : LivePath::Shader;
    decided_ = true;
}

void LivePathTrial::settle(LivePath path, std::string reason) {
    current_ = path;
    decided_ = true;
    reason_ = std::move(reason);
}

void LivePathTrial::weights_still_for(int frames) {
    if (!decided_ || !reason_.empty()) return;
    const bool settled = frames >= kSettledFrames;
    if (settled && current_ == LivePath::Shader && median(baked_ms_) < median(shader_ms_)) {
        current_ = LivePath::Bake;
        baking_settled_ = true;
    } else if (!settled && baking_settled_ && frames == 0) {
        current_ = LivePath::Shader;
        baking_settled_ = false;
    }
}

std::string LivePathTrial::summary() const {
    if (!reason_.empty()) return to_string(current_) + " (" + reason_ + ")";
    char text[224];
    std::snprintf(text, sizeof text,
                  "%s (measured: shader %.0f ms per frame; bake %.0f ms + baked render %.0f ms)%s",
                  to_string(current_).c_str(), median(shader_ms_), median(bake_ms_),
                  median(baked_ms_),
                  baking_settled_ ? ", baked while the weights stand still" : "");
    return text;
}

}  // namespace volpaint
