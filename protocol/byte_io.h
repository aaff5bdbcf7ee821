#pragma once
// Little-endian fixed-width fields in binary payloads. The reader throws ProtocolError
// (bad_payload) instead of reading past the end, naming the message it was reading.
#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "protocol/frame.h"

namespace volpaint::protocol {

static_assert(std::endian::native == std::endian::little, "payloads are copied as little-endian");

class ByteWriter {
  public:
    template <typename T>
    void put(T value) {
        static_assert(std::is_arithmetic_v<T>);
        const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
        bytes_.insert(bytes_.end(), p, p + sizeof(T));
    }
    void reserve(std::size_t n) { bytes_.reserve(n); }
    std::vector<std::uint8_t>& bytes() { return bytes_; }

  private:
    std::vector<std::uint8_t> bytes_;
};

class ByteReader {
  public:
    ByteReader(std::span<const std::uint8_t> bytes, const char* what)
        : bytes_(bytes), what_(what) {}

    template <typename T>
    T get() {
        static_assert(std::is_arithmetic_v<T>);
        T value;
        std::memcpy(&value, take(sizeof(T)).data(), sizeof(T));
        return value;
    }
    std::span<const std::uint8_t> take(std::size_t n) {
        if (n > remaining())
            throw ProtocolError(ErrorCode::BadPayload, std::string(what_) +
                                                           " payload ends early: needs " +
                                                           std::to_string(n) + " more bytes, has " +
                                                           std::to_string(remaining()));
        auto out = bytes_.subspan(at_, n);
        at_ += n;
        return out;
    }
    std::size_t remaining() const { return bytes_.size() - at_; }
    void expect_end() const {
        if (remaining() != 0)
            throw ProtocolError(ErrorCode::BadPayload, std::string(what_) + " payload has " +
                                                           std::to_string(remaining()) +
                                                           " bytes left over");
    }

  private:
    std::span<const std::uint8_t> bytes_;
    std::size_t at_ = 0;
    const char* what_;
};

}  // namespace volpaint::protocol
