#include "common/volume/phantom.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "common/base/random.h"

namespace volpaint {

namespace {

// One SplitMix64 output for state x: a stateless hash of integer coordinates.
std::uint64_t splitmix64(std::uint64_t x) {
    return SplitMix64(x).next();
}

// Uniform in [0, 1) from integer coordinates: order-free and thread-free, hence reproducible.
float hash_uniform(std::uint64_t seed, std::int64_t x, std::int64_t y, std::int64_t z,
                   std::uint64_t stream) {
    std::uint64_t h = splitmix64(seed ^ (stream * 0x632be59bd9b4e019ull));
    h = splitmix64(h ^ static_cast<std::uint64_t>(x));
    h = splitmix64(h ^ static_cast<std::uint64_t>(y));
    h = splitmix64(h ^ static_cast<std::uint64_t>(z));
    return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);
}

// Roughly normal (mean 0, sd 1): a sum of four uniforms, rescaled.
float hash_normal(std::uint64_t seed, std::int64_t x, std::int64_t y, std::int64_t z,
                  std::uint64_t stream) {
    float s = 0;
    for (std::uint64_t k = 0; k < 4; ++k) s += hash_uniform(seed, x, y, z, stream * 4 + k);
    return (s - 2.0f) * 1.7320508f;
}

// Smooth noise in [0, 1): trilinear interpolation of lattice values `cell` voxels apart.
float value_noise(std::uint64_t seed, std::int64_t x, std::int64_t y, std::int64_t z, float cell,
                  std::uint64_t stream) {
    const float fx = x / cell, fy = y / cell, fz = z / cell;
    const auto ix = static_cast<std::int64_t>(std::floor(fx));
    const auto iy = static_cast<std::int64_t>(std::floor(fy));
    const auto iz = static_cast<std::int64_t>(std::floor(fz));
    const float tx = fx - ix, ty = fy - iy, tz = fz - iz;
    float v = 0;
    for (int c = 0; c < 8; ++c) {
        const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
        const float w = (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dz ? tz : 1 - tz);
        v += w * hash_uniform(seed, ix + dx, iy + dy, iz + dz, stream);
    }
    return v;
}

// Coordinates of voxel i in [-1, 1].
float centred(std::int64_t i, int size) {
    return (static_cast<float>(i) + 0.5f) / size * 2.0f - 1.0f;
}

float clamp_byte(float v) {
    return std::clamp(v, 0.0f, 255.0f);
}

void check_size(int size) {
    if (size < 8 || size > 256) throw std::invalid_argument("phantom size must be 8..256");
}

// What a loader would have recorded, so phantoms print and travel like loaded volumes.
void describe_source(Volume& v, const char* name, DataType type) {
    v.source.path = name;
    v.source.datatype = type;
    std::tie(v.source.original_min, v.source.original_max) = v.value_range();
}

enum class HeadTissue { Background, Scalp, Skull, Shell, Brain };

HeadTissue head_tissue(float x, float y, float z) {
    const float q = std::sqrt(x * x / 0.64f + y * y / 0.81f + z * z / 0.64f);
    if (q < 0.68f) return HeadTissue::Brain;
    if (q < 0.82f) return HeadTissue::Shell;
    if (q < 0.88f) return HeadTissue::Skull;
    if (q < 0.96f) return HeadTissue::Scalp;
    return HeadTissue::Background;
}

float head_value(HeadTissue t, std::uint64_t seed, std::int64_t x, std::int64_t y, std::int64_t z,
                 int size) {
    const float cell = std::max(3.0f, size / 12.0f);
    switch (t) {
        case HeadTissue::Brain:  // smooth blotches: neighbours agree with the centre
            return 100 + 60 * (value_noise(seed, x, y, z, cell, 1) - 0.5f) +
                   3 * hash_normal(seed, x, y, z, 2);
        case HeadTissue::Shell:  // same range, speckled: neighbours disagree
            return 100 + 60 * (hash_uniform(seed, x, y, z, 3) - 0.5f) * 0.6f +
                   3 * hash_normal(seed, x, y, z, 2);
        case HeadTissue::Skull:
            return 210 + 8 * hash_normal(seed, x, y, z, 4);
        case HeadTissue::Scalp:
            return 85 + 12 * hash_normal(seed, x, y, z, 5);
        case HeadTissue::Background:
            return 10 + 4 * hash_normal(seed, x, y, z, 6);
    }
    return 0;
}

}  // namespace

Phantom make_head_phantom(int size, std::uint64_t seed) {
    check_size(size);
    const Dims d{size, size, size};
    // Stored as the uint8 a scanner's file of it would hold, one byte a voxel.
    Phantom p{Volume(d, 1, {}, DataType::UInt8), LabelVolume(d)};
    const std::span<std::uint8_t> bytes = p.volume.stored_as<std::uint8_t>();
    for (std::int64_t z = 0; z < size; ++z)
        for (std::int64_t y = 0; y < size; ++y)
            for (std::int64_t x = 0; x < size; ++x) {
                const HeadTissue t =
                    head_tissue(centred(x, size), centred(y, size), centred(z, size));
                bytes[p.volume.index(x, y, z)] = static_cast<std::uint8_t>(
                    std::round(clamp_byte(head_value(t, seed, x, y, z, size))));
                p.truth.at(x, y, z) = t == HeadTissue::Brain;
            }
    describe_source(p.volume, "phantom:head", DataType::UInt8);
    return p;
}

Phantom make_rgb_phantom(int size, std::uint64_t seed) {
    check_size(size);
    const Dims d{size, size, size};
    Phantom p{Volume(d, 3, {}, DataType::RGB24), LabelVolume(d)};
    const std::span<std::uint8_t> bytes = p.volume.stored_as<std::uint8_t>();
    constexpr float kTissue[3] = {180, 95, 75};
    constexpr float kIce[3] = {225, 228, 236};
    const float cell = std::max(2.0f, size / 20.0f);
    for (std::int64_t z = 0; z < size; ++z)
        for (std::int64_t y = 0; y < size; ++y)
            for (std::int64_t x = 0; x < size; ++x) {
                const float u = centred(x, size), v = centred(y, size), w = centred(z, size);
                const bool target = (u + 0.42f) * (u + 0.42f) + v * v + w * w < 0.33f * 0.33f;
                const bool distractor = (u - 0.42f) * (u - 0.42f) + v * v + w * w < 0.33f * 0.33f;
                float shade = 0;
                if (target) shade = 70 * (value_noise(seed, x, y, z, cell, 10) - 0.5f);
                if (distractor) shade = 70 * 0.6f * (hash_uniform(seed, x, y, z, 11) - 0.5f);
                for (int c = 0; c < 3; ++c) {
                    const float base = target || distractor ? kTissue[c] + shade : kIce[c];
                    bytes[p.volume.index(x, y, z) + std::size_t(c)] = static_cast<std::uint8_t>(
                        std::round(clamp_byte(base + 3 * hash_normal(seed, x, y, z, 12 + c))));
                }
                p.truth.at(x, y, z) = target;
            }
    describe_source(p.volume, "phantom:rgb", DataType::RGB24);
    return p;
}

}  // namespace volpaint
