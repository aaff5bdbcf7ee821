// libFuzzer target: arbitrary bytes as a session file through load_session (header, CRC, JSON
// limits, the document). Anything but a Session or a SessionError (a crash, a sanitizer report,
// another exception) is a bug. The CRC is fixed up for every input first, else almost every
// mutation would stop at it and the document would never be reached.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <zlib.h>

#include "common/session/session.h"

namespace {

constexpr std::size_t kHeaderBytes = 28;

std::vector<std::uint8_t> with_valid_crc(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> bytes(data, data + size);
    if (bytes.size() < kHeaderBytes) return bytes;
    const auto crc = static_cast<std::uint32_t>(
        crc32(0, bytes.data() + kHeaderBytes, static_cast<uInt>(bytes.size() - kHeaderBytes)));
    std::memcpy(bytes.data() + 24, &crc, 4);
    return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // The reader takes a path: one file per fuzzing process, rewritten for every input.
    const auto path = std::filesystem::temp_directory_path() /
                      ("volpaint-session-fuzz-" + std::to_string(getpid()) + ".vps");
    const auto bytes = with_valid_crc(data, size);
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    try {
        const volpaint::Session s = volpaint::load_session(path.string());
        if (s.materials.empty()) __builtin_trap();  // a loaded session has a material
    } catch (const volpaint::SessionError&) {
    }
    return 0;
}
