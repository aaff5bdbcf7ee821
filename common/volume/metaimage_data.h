#pragma once
// Where a MetaImage header (.mha, .mhd) says its voxels are, read the way MetaIO (ITK's reader)
// reads it, so that the files MetaIO will open can be checked before it does: MetaIO leaves a
// missing or short slice unfilled with only a line on stderr, inflates a short zlib stream
// without a word, and passes a "%" pattern to sprintf as its format.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace volpaint {

struct MetaImageData {
    enum class Kind { Local, File, List, Pattern };
    Kind kind = Kind::Local;
    // File: the one name; List and Pattern: one name per file in voxel order. As the header gives
    // them: relative to its folder unless absolute.
    std::vector<std::string> files;
    std::int64_t voxels_per_file = 0;              // Local and File: every voxel
    std::uint64_t data_offset = 0;                 // Local: the byte after the ElementDataFile line
    bool compressed = false;                       // CompressedData = True
    std::optional<std::uint64_t> compressed_size;  // CompressedDataSize, when given
};

// `header`: the header file's first bytes (at least through its ElementDataFile line and, for a
// LIST, the names after it); `dims`: the sizes ITK read from its DimSize. Throws VolumeError
// naming `name` for a header without ElementDataFile, a LIST with fewer names than slices, a
// pattern that is not one integer conversion or does not yield one file per slice, or a name
// too long for MetaIO's buffers.
MetaImageData parse_metaimage_data(std::string_view header, std::span<const std::int64_t> dims,
                                   const std::string& name);

}  // namespace volpaint
