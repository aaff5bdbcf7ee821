// libFuzzer target: the NRRD header parser that finds where a file's voxels are and whether the
// file can hold what the header declares, before ITK allocates for them. Any input must end in a
// layout or a VolumeError; the shortfall check must answer for any sizes.
#include <cstddef>
#include <cstdint>
#include <span>

#include "common/base/volume_error.h"
#include "common/volume/nrrd_header.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const volpaint::NrrdLayout layout =
            volpaint::parse_nrrd_layout(std::span(data, size), "fuzz-input");
        if (layout.header_bytes > size) __builtin_trap();
        for (std::uint64_t stored : {std::uint64_t{0}, std::uint64_t{size}, ~std::uint64_t{0}})
            for (std::size_t value_bytes : {0, 1, 8})
                (void)volpaint::nrrd_shortfall(layout, stored, value_bytes, size);
    } catch (const volpaint::VolumeError&) {
    }
    return 0;
}
