#pragma once
// The bytes of a VPSESS01 file made by hand (header, JSON document, weight block, CRC over both),
// for tests of documents the writer would never produce.
#include <cstdint>
#include <cstring>
#include <string>

#include <zlib.h>

namespace volpaint::testing {

inline std::string session_file(const std::string& json, const std::string& block) {
    std::string out(28, '\0');
    std::memcpy(out.data(), "VPSESS01", 8);
    const std::uint64_t sizes[2] = {json.size(), block.size()};
    std::memcpy(out.data() + 8, sizes, 16);
    const std::string body = json + block;
    const auto crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
    std::memcpy(out.data() + 24, &crc, 4);
    return out + body;
}

}  // namespace volpaint::testing
