#pragma once
// The one piece of DICOM volpaint parses itself: whether a file cut short ends inside its Part 10
// meta header. GDCM aborts (an assertion, not an exception) on such files, so the ITK adapter asks
// this first; kept free of ITK so the libFuzzer target (tests/fuzz/dicom_meta_fuzz.cpp) drives it.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace volpaint {

// Bytes of a file's start that dicom_meta_truncation looks at.
inline constexpr std::size_t kDicomMetaProbeBytes = 144;

// `head`: the first bytes of a file (up to kDicomMetaProbeBytes), `file_size`: its whole size.
// The reason when it carries DICOM's "DICM" mark but ends inside the meta group (0002) whose
// length (0002,0000) declares; nullopt for a complete meta header or a file that is not DICOM.
std::optional<std::string> dicom_meta_truncation(std::span<const std::uint8_t> head,
                                                 std::uintmax_t file_size);

}  // namespace volpaint
