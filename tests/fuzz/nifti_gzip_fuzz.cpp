// libFuzzer target: the streaming gzip path of NIfTI reading. The first byte picks a gzip member
// size (1..256 bytes), the rest is a .nii compressed as members that small, so the header, its
// extensions, the voxels and any trailing data are cut across member ends; a gzip input is also
// read as it is. Any input must end in a Volume or a VolumeError, never a crash or a sanitizer
// report, and never inflate more than the header declares plus the trailing slack.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/base/volume_error.h"
#include "common/volume/deflate_writer.h"
#include "common/volume/volume_io.h"

namespace {

void load(std::span<const std::uint8_t> bytes) {
    const volpaint::LoadOptions options{.max_bytes = 64ull << 20};
    try {
        const volpaint::Volume v = volpaint::load_nifti_from_memory(bytes, "fuzz-input", options);
        if (v.value_count() != static_cast<std::size_t>(v.dims().count()) * v.channels())
            __builtin_trap();
    } catch (const volpaint::VolumeError&) {
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::span<const std::uint8_t> nii(data + 1, size - 1);
    const volpaint::GzipOptions gzip{.level = 1, .member_bytes = 1u + data[0], .threads = 1};
    std::vector<std::uint8_t> stream;
    for (const auto& member : volpaint::gzip_members(nii, "fuzz-input", gzip))
        stream.insert(stream.end(), member.begin(), member.end());
    load(stream);
    load(nii);
    return 0;
}
