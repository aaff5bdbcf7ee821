// libFuzzer target: the NIfTI header parser, the gzip path and voxel decoding of a whole in-memory
// .nii(.gz). Any input must end in a Volume or a VolumeError, never a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <span>

#include "common/base/volume_error.h"
#include "common/volume/volume_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const volpaint::LoadOptions options{.max_bytes = 64ull << 20};
    try {
        const volpaint::Volume v =
            volpaint::load_nifti_from_memory(std::span(data, size), "fuzz-input", options);
        if (v.value_count() != static_cast<std::size_t>(v.dims().count()) * v.channels())
            __builtin_trap();
    } catch (const volpaint::VolumeError&) {
    }
    return 0;
}
