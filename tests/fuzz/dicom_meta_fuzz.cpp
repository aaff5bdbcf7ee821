// libFuzzer target: the DICOM element-length walk the ITK adapter makes before GDCM opens a
// file (common/volume/dicom_meta.h). Any input must give a verdict, never a crash.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include "common/volume/dicom_meta.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const std::uint8_t> bytes(data, size);
    const auto head = bytes.first(std::min(size, volpaint::kDicomProbeBytes));
    (void)volpaint::dicom_truncation(head, size);
    (void)volpaint::dicom_truncation(head, size / 2);  // the same start, a shorter file
    return 0;
}
