#pragma once
// Little helpers to read and write fixed-width numbers from byte buffers in a chosen byte order.
#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace volpaint {

template <typename T>
T byteswap_value(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&v, b, sizeof(T));
    return v;
}

template <typename T>
T load_value(const std::uint8_t* p, bool swapped) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return swapped ? byteswap_value(v) : v;
}

template <typename T>
void store_value(std::uint8_t* p, T v, bool swapped) {
    if (swapped) v = byteswap_value(v);
    std::memcpy(p, &v, sizeof(T));
}

inline bool host_is_big_endian() {
    return std::endian::native == std::endian::big;
}

}  // namespace volpaint
