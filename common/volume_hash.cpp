#include "common/volume_hash.h"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace volpaint {

static_assert(std::endian::native == std::endian::little,
              "the volume hash reads floats as little-endian bytes");

namespace {

constexpr std::uint64_t kPrime1 = 0x9E3779B185EBCA87ULL;
constexpr std::uint64_t kPrime2 = 0xC2B2AE3D27D4EB4FULL;
constexpr std::uint64_t kPrime3 = 0x165667B19E3779F9ULL;
constexpr std::uint64_t kPrime4 = 0x85EBCA77C2B2AE63ULL;
constexpr std::uint64_t kPrime5 = 0x27D4EB2F165667C5ULL;

std::uint64_t read64(const std::uint8_t* p) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    return v;
}
std::uint32_t read32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}
std::uint64_t round_step(std::uint64_t acc, std::uint64_t input) {
    acc += input * kPrime2;
    acc = std::rotl(acc, 31);
    return acc * kPrime1;
}
std::uint64_t merge_round(std::uint64_t h, std::uint64_t acc) {
    h ^= round_step(0, acc);
    return h * kPrime1 + kPrime4;
}
void consume_stripe(std::uint64_t (&acc)[4], const std::uint8_t* p) {
    acc[0] = round_step(acc[0], read64(p));
    acc[1] = round_step(acc[1], read64(p + 8));
    acc[2] = round_step(acc[2], read64(p + 16));
    acc[3] = round_step(acc[3], read64(p + 24));
}

template <typename T>
void append_le(Xxh64& h, T value) {
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    h.update(bytes);
}

}  // namespace

Xxh64::Xxh64(std::uint64_t seed)
    : acc_{seed + kPrime1 + kPrime2, seed + kPrime2, seed, seed - kPrime1}, seed_(seed) {}

void Xxh64::update(std::span<const std::uint8_t> bytes) {
    const std::uint8_t* p = bytes.data();
    std::size_t n = bytes.size();
    total_ += n;
    if (buffered_ > 0) {
        const std::size_t take = std::min(n, sizeof(buffer_) - buffered_);
        std::memcpy(buffer_ + buffered_, p, take);
        buffered_ += take;
        p += take;
        n -= take;
        if (buffered_ < sizeof(buffer_)) return;
        consume_stripe(acc_, buffer_);
        buffered_ = 0;
    }
    for (; n >= 32; p += 32, n -= 32) consume_stripe(acc_, p);
    std::memcpy(buffer_, p, n);
    buffered_ = n;
}

std::uint64_t Xxh64::digest() const {
    std::uint64_t h;
    if (total_ >= 32) {
        h = std::rotl(acc_[0], 1) + std::rotl(acc_[1], 7) + std::rotl(acc_[2], 12) +
            std::rotl(acc_[3], 18);
        for (std::uint64_t a : acc_) h = merge_round(h, a);
    } else {
        h = seed_ + kPrime5;
    }
    h += total_;
    const std::uint8_t* p = buffer_;
    std::size_t n = buffered_;
    for (; n >= 8; p += 8, n -= 8) {
        h ^= round_step(0, read64(p));
        h = std::rotl(h, 27) * kPrime1 + kPrime4;
    }
    if (n >= 4) {
        h ^= std::uint64_t(read32(p)) * kPrime1;
        h = std::rotl(h, 23) * kPrime2 + kPrime3;
        p += 4;
        n -= 4;
    }
    for (; n > 0; ++p, --n) {
        h ^= *p * kPrime5;
        h = std::rotl(h, 11) * kPrime1;
    }
    h ^= h >> 33;
    h *= kPrime2;
    h ^= h >> 29;
    h *= kPrime3;
    h ^= h >> 32;
    return h;
}

std::uint64_t xxh64(std::span<const std::uint8_t> bytes, std::uint64_t seed) {
    Xxh64 h(seed);
    h.update(bytes);
    return h.digest();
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
    const auto& data = volume.data();
    h.update(
        std::span(reinterpret_cast<const std::uint8_t*>(data.data()), data.size() * sizeof(float)));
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
