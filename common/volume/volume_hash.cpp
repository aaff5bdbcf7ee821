#include "common/volume/volume_hash.h"

#include <xxhash.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <new>
#include <stdexcept>
#include <vector>

namespace volpaint {

static_assert(std::endian::native == std::endian::little,
              "the volume hash reads floats as little-endian bytes");

namespace {

template <typename T>
void append_le(Xxh64& h, T value) {
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    h.update(bytes);
}

}  // namespace

// The library's state lives in the library's allocation; this owns it.
struct Xxh64::State {
    XXH64_state_t* xxh = XXH64_createState();
    State() = default;
    State(const State&) = delete;
    State& operator=(const State&) = delete;
    ~State() { XXH64_freeState(xxh); }
};

Xxh64::Xxh64(std::uint64_t seed) : state_(std::make_unique<State>()) {
    if (!state_->xxh) throw std::bad_alloc();
    XXH64_reset(state_->xxh, seed);
}

Xxh64::~Xxh64() = default;

void Xxh64::update(std::span<const std::uint8_t> bytes) {
    XXH64_update(state_->xxh, bytes.data(), bytes.size());
}

std::uint64_t Xxh64::digest() const {
    return XXH64_digest(state_->xxh);
}

std::uint64_t xxh64(std::span<const std::uint8_t> bytes, std::uint64_t seed) {
    return XXH64(bytes.data(), bytes.size(), seed);
}

std::uint64_t volume_hash(const Volume& volume) {
    Xxh64 h;
    static constexpr char kTag[8] = {'V', 'P', 'V', 'O', 'L', 'H', '0', '1'};
    h.update(std::span(reinterpret_cast<const std::uint8_t*>(kTag), sizeof kTag));
    append_le<std::int64_t>(h, volume.dims().x);
    append_le<std::int64_t>(h, volume.dims().y);
    append_le<std::int64_t>(h, volume.dims().z);
    append_le<std::int32_t>(h, volume.channels());
    append_le<float>(h, volume.spacing().x);
    append_le<float>(h, volume.spacing().y);
    append_le<float>(h, volume.spacing().z);
    // The float32 values, whatever the stored type: a volume hashes the same stored as uint16 or
    // as its float32 copy, so sessions and results name it the same either way.
    if (volume.stored_type() == DataType::Float32) {
        const auto data = volume.floats();
        h.update(std::span(reinterpret_cast<const std::uint8_t*>(data.data()), data.size_bytes()));
        return h.digest();
    }
    constexpr std::size_t kSlab = std::size_t{1} << 16;
    std::vector<float> slab(std::min(kSlab, volume.value_count()));
    for (std::size_t at = 0; at < volume.value_count(); at += slab.size()) {
        const auto part = std::span(slab).first(std::min(slab.size(), volume.value_count() - at));
        volume.values(at, part);
        h.update(std::span(reinterpret_cast<const std::uint8_t*>(part.data()), part.size_bytes()));
    }
    return h.digest();
}

std::string format_volume_hash(std::uint64_t hash) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string text = "xxh64:";
    for (int shift = 60; shift >= 0; shift -= 4) text += kHex[(hash >> shift) & 0xF];
    return text;
}

std::uint64_t parse_volume_hash(const std::string& text) {
    const std::string prefix = "xxh64:";
    if (text.size() != prefix.size() + 16 || text.compare(0, prefix.size(), prefix) != 0)
        throw std::invalid_argument("volume hash '" + text + "' is not 'xxh64:' + 16 hex digits");
    std::uint64_t value = 0;
    for (std::size_t i = prefix.size(); i < text.size(); ++i) {
        const char c = text[i];
        int digit;
        if (c >= '0' && c <= '9')
            digit = c - '0';
        else if (c >= 'a' && c <= 'f')
            digit = c - 'a' + 10;
        else
            throw std::invalid_argument("volume hash '" + text + "' has a non-hex digit");
        value = (value << 4) | std::uint64_t(digit);
    }
    return value;
}

}  // namespace volpaint
