// libFuzzer target: the detached-header readers that decide which data files a MetaImage or
// NRRD header names before ITK opens them (common/volume/metaimage_data.h, nrrd_data_files.h):
// LIST names, numbered patterns handed to snprintf, CompressedDataSize. The first two bytes pick
// the dimensions; any input must give files or a VolumeError, never a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "common/base/volume_error.h"
#include "common/volume/metaimage_data.h"
#include "common/volume/nrrd_data_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2) return 0;
    const std::vector<std::int64_t> dims = {1 + data[0] % 16, 1 + data[1] % 16,
                                            1 + (data[0] ^ data[1]) % 64};
    const std::string_view header(reinterpret_cast<const char*>(data) + 2, size - 2);
    try {
        (void)volpaint::parse_metaimage_data(header, dims, "fuzz.mhd");
    } catch (const volpaint::VolumeError&) {
    }
    try {
        (void)volpaint::nrrd_data_file_names(header, "fuzz.nhdr");
    } catch (const volpaint::VolumeError&) {
    }
    return 0;
}
