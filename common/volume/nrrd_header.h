#pragma once
// Where a NRRD file keeps its voxels, read from its header's text alone, so the bytes the header
// declares are checked against the bytes there before ITK allocates (and touches) a buffer for
// them. Kept apart from ITK so the fuzz target drives the parser alone.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace volpaint {

// The header is read from at most this many bytes of the file's start.
inline constexpr std::size_t kNrrdHeaderProbeBytes = 1 << 20;

struct NrrdLayout {
    std::string encoding = "raw";    // raw, gzip, bzip2, ascii, hex (the canonical names)
    std::string data_file;           // empty: attached, after the header's blank line
    bool several_files = false;      // "data file: LIST" or a pattern: one slab per file
    std::uint64_t header_bytes = 0;  // through the blank line that ends an attached header
    std::int64_t byte_skip = 0;      // -1: the data is the file's last bytes
};

// Parses the header at the start of `head` ("NRRD000n", then "field: value" lines). Throws
// VolumeError naming `name` for a missing magic, a header not ended within the bytes given (when
// attached), or an unknown encoding.
NrrdLayout parse_nrrd_layout(std::span<const std::uint8_t> head, const std::string& name);

// Why `data_bytes` bytes of the data file (the whole file holding an attached header too) cannot
// hold `stored_bytes` of voxels in this layout; nothing when they can (or, for bzip2, when no
// bound is known). Gzip inflates at most 1032-fold, text takes at least two characters a value.
std::optional<std::string> nrrd_shortfall(const NrrdLayout& layout, std::uint64_t stored_bytes,
                                          std::size_t value_bytes, std::uint64_t data_bytes);

}  // namespace volpaint
