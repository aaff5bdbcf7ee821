#pragma once
// The one piece of DICOM volpaint parses itself: whether a file cut short ends inside the elements
// before its pixels. GDCM 3.0 aborts (an assertion, not an exception) on a file cut anywhere from
// its meta header to its pixel data, so the ITK adapter asks this first; kept free of ITK so the
// libFuzzer target (tests/fuzz/dicom_meta_fuzz.cpp) drives it.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace volpaint {

// Bytes of a file's start that dicom_truncation looks at; elements past them are not walked.
inline constexpr std::size_t kDicomProbeBytes = 64 * 1024;

// `head`: the first bytes of a file (up to kDicomProbeBytes), `file_size`: its whole size. Walks
// the meta group and then the data set's element headers (explicit or implicit VR little endian, as
// its first element shows; it stops, finding nothing, at a sequence of undefined length, a
// big-endian or deflated data set, or the pixel data) and returns the reason when the file carries
// DICOM's "DICM" mark but an element runs past its end; nullopt when none does or the file is not
// DICOM.
std::optional<std::string> dicom_truncation(std::span<const std::uint8_t> head,
                                            std::uintmax_t file_size);

// Whether the meta header names an explicit-VR transfer syntax but the data set's first element
// has no VR (a few writers encode implicit VR under JPEG's syntaxes). GDCM reads such a file only
// after trying it as explicit VR, allocating what garbage lengths ask for: seconds per read.
bool dicom_implicit_under_explicit(std::span<const std::uint8_t> head);

}  // namespace volpaint
