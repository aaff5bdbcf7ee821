// libFuzzer target: the DICOM meta-header length check the ITK adapter makes before GDCM opens a
// file (common/volume/dicom_meta.h). Any input must give a verdict, never a crash.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include "common/volume/dicom_meta.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const std::uint8_t> bytes(data, size);
    const auto head = bytes.first(std::min(size, volpaint::kDicomMetaProbeBytes));
    (void)volpaint::dicom_meta_truncation(head, size);
    (void)volpaint::dicom_meta_truncation(head, size / 2);  // the same start, a shorter file
    return 0;
}
