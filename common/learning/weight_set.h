#pragma once
// The newest weights of one material's network: a value, published by the trainer, carried by the
// wire, uploaded by the renderer. Normalisation is folded into layer 1, so inputs are raw feature
// values in the volume's own units (see FeatureSpec for their order).
//
// Two encodings, each written and read here only: JSON (to_json / from_json, for the
// volpaint-weights/1 file) and a binary record (encode_weight_set / decode_weight_set, for the
// WEIGHTS message and the session file). Every reader checks with WeightSet::validate.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/features/position_box.h"

namespace volpaint {

// The largest network any reader accepts, checked before allocating. The binary record carries
// the shape as two u16; real networks are far smaller (at most 45 inputs, 64 hidden units).
inline constexpr int kMaxWeightSetInputs = 1024;
inline constexpr int kMaxWeightSetHidden = 1024;

// 1 / (1 + e^-x) without overflow for any finite x (and +-inf): the exponent is clamped, since
// beyond |x| = 88 the float result is 0 or 1 to the last bit anyway.
inline float stable_sigmoid(float x) {
    if (std::isnan(x)) return 0.5f;
    const float t = std::fmin(std::fmax(x, -88.0f), 88.0f);
    return 1.0f / (1.0f + std::exp(-t));
}

struct WeightSet {
    std::uint32_t material_id = 0;
    std::uint64_t version = 0;
    int inputs = 0;
    int hidden = 0;
    std::vector<float> w1;  // hidden x inputs, row-major: w1[h * inputs + i]
    std::vector<float> b1;  // hidden
    std::vector<float> w2;  // hidden
    float b2 = 0;
    PositionBox box;  // position inputs are computed from positions clamped into it

    bool shape_ok() const {
        return inputs > 0 && hidden > 0 && w1.size() == std::size_t(inputs) * hidden &&
               b1.size() == std::size_t(hidden) && w2.size() == std::size_t(hidden);
    }
    // Throws std::invalid_argument naming the material and the fault: a shape outside
    // 1..kMaxWeightSet*, arrays that do not fit the shape, a NaN or infinite weight, or a box
    // that is not 0 <= lo <= hi <= 1 on every axis.
    void validate() const;
    // Plain scalar reference evaluation: the probability of "material" for one input vector
    // (whose position inputs were computed from a position already clamped into box).
    float evaluate(std::span<const float> input) const {
        float out = b2;
        for (int h = 0; h < hidden; ++h) {
            float a = b1[h];
            for (int i = 0; i < inputs; ++i) a += w1[std::size_t(h) * inputs + i] * input[i];
            out += w2[h] * stable_sigmoid(a);
        }
        return stable_sigmoid(out);
    }
    bool operator==(const WeightSet&) const = default;
};

// {"material_id", "version", "inputs", "hidden", "w1", "b1", "w2", "b2", "position_box":
// {"lo": [x, y, z], "hi": [x, y, z]}}; a file without "position_box" (an older trainer's) clamps
// nothing.
void to_json(nlohmann::json& j, const WeightSet& w);
// Validates; throws std::invalid_argument naming the field or the fault.
void from_json(const nlohmann::json& j, WeightSet& w);

// The binary record, little-endian: u32 material id, u64 version, u16 inputs, u16 hidden, then
// float32 w1[hidden * inputs], b1[hidden], w2[hidden], b2, then (layout WithBox, protocol 2 and
// session format 3) float32 box lo[3], hi[3]. protocol/README.md documents it as part of the
// WEIGHTS message.
inline constexpr std::size_t kWeightSetRecordHeaderBytes = 16;
enum class WeightRecordLayout {
    WithoutBox,  // session format 2: a record read this way clamps nothing
    WithBox,     // what is written
};
std::size_t weight_set_record_bytes(const WeightSet& w);
// Appends w's record (WithBox) to out; validates first (throws std::invalid_argument), so no
// record is written that decode_weight_set would refuse.
void encode_weight_set(const WeightSet& w, std::vector<std::uint8_t>& out);
// Reads the record at the front of `bytes` and advances `bytes` past it. Throws
// std::invalid_argument naming the material when the record is cut short (checked before
// allocating) or does not validate.
WeightSet decode_weight_set(std::span<const std::uint8_t>& bytes,
                            WeightRecordLayout layout = WeightRecordLayout::WithBox);

}  // namespace volpaint
