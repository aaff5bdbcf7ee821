#include "common/volume/dicom_meta.h"

#include <string_view>

namespace volpaint {

namespace {

constexpr std::size_t kMarkAt = 128;         // after the preamble
constexpr std::size_t kGroupLengthAt = 132;  // (0002,0000) UL, explicit VR little endian
constexpr std::size_t kGroupValueAt = 140;

bool has_mark(std::span<const std::uint8_t> head) {
    return head.size() >= kMarkAt + 4 &&
           std::string_view(reinterpret_cast<const char*>(head.data()) + kMarkAt, 4) == "DICM";
}

}  // namespace

std::optional<std::string> dicom_meta_truncation(std::span<const std::uint8_t> head,
                                                 std::uintmax_t file_size) {
    if (!has_mark(head)) return std::nullopt;
    if (head.size() < kDicomMetaProbeBytes || file_size < kDicomMetaProbeBytes)
        return "truncated inside its DICOM meta header";
    const std::uint8_t* p = head.data() + kGroupLengthAt;
    const bool group_length =
        p[0] == 2 && p[1] == 0 && p[2] == 0 && p[3] == 0 && p[4] == 'U' && p[5] == 'L';
    if (!group_length) return std::nullopt;  // no declared length: GDCM reads it as it can
    const std::uint8_t* v = head.data() + kGroupValueAt;
    const std::uintmax_t length = std::uintmax_t{v[0]} | std::uintmax_t{v[1]} << 8 |
                                  std::uintmax_t{v[2]} << 16 | std::uintmax_t{v[3]} << 24;
    if (file_size < kDicomMetaProbeBytes + length)
        return "truncated inside its DICOM meta header (group 0002 declares " +
               std::to_string(length) + " bytes)";
    return std::nullopt;
}

}  // namespace volpaint
