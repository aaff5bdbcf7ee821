#include "common/volume/metaimage_files.h"

#include <filesystem>

#include "common/base/volume_error.h"
#include "common/volume/data_file_reference.h"
#include "common/volume/header_words.h"
#include "common/volume/inflated_size.h"
#include "common/volume/metaimage_data.h"

namespace volpaint {

namespace fs = std::filesystem;

namespace {

// Most headers end within the first bytes (an .mha's voxels follow); a LIST of names lives in the
// header, so a header that does not parse within them is read again up to the larger bound.
constexpr std::uint64_t kFirstHeaderBytes = 64 << 10;
constexpr std::uint64_t kMaxHeaderBytes = 16 << 20;

MetaImageData read_header(const std::string& path, std::span<const std::int64_t> dims) {
    try {
        return parse_metaimage_data(header_prefix(path, kFirstHeaderBytes), dims, path);
    } catch (const VolumeError&) {
        if (fs::file_size(path) <= kFirstHeaderBytes) throw;
    }
    return parse_metaimage_data(header_prefix(path, kMaxHeaderBytes), dims, path);
}

// One file of voxels to check: where, from which byte, how many bytes it must give, and what
// messages call it ("its voxels", "slice 3").
struct DataPiece {
    fs::path file;
    std::string reference;  // as the header names it
    std::string what;
    std::uint64_t offset = 0;
    std::uint64_t bytes = 0;
    bool compressed = false;
    std::uint64_t compressed_size = 0;  // 0: to the file's end
};

std::string where(const DataPiece& piece) {
    return piece.what + " (" + piece.file.string() + ")";
}

void check_compressed(const std::string& header, const DataPiece& piece) {
    const std::uintmax_t held = fs::file_size(piece.file);
    const std::uint64_t available = held > piece.offset ? held - piece.offset : 0;
    if (piece.compressed_size > available)
        throw VolumeError(header, "CompressedDataSize says " +
                                      std::to_string(piece.compressed_size) + " bytes of " +
                                      where(piece) + ", the file holds " +
                                      std::to_string(available) + " from the voxels' start");
    const InflatedSize got =
        inflated_size(piece.file.string(), piece.offset, piece.compressed_size, piece.bytes);
    if (got.bytes == piece.bytes) return;
    if (got.bytes > piece.bytes)
        throw VolumeError(header, "the compressed data of " + where(piece) +
                                      " inflate to more than the " + std::to_string(piece.bytes) +
                                      " bytes the header asks for");
    throw VolumeError(header, "the compressed data of " + where(piece) + " inflate to " +
                                  std::to_string(got.bytes) + " bytes, the header asks for " +
                                  std::to_string(piece.bytes) +
                                  (got.problem.empty() ? "" : " (" + got.problem + ")"));
}

void check_piece(const std::string& header, const DataPiece& piece) {
    if (piece.compressed) return check_compressed(header, piece);
    const std::uintmax_t held = fs::file_size(piece.file);
    if (held < piece.offset + piece.bytes)
        throw VolumeError(
            header,
            "truncated: " + where(piece) + " needs " + std::to_string(piece.bytes) + " bytes" +
                (piece.offset ? " from byte " + std::to_string(piece.offset) : std::string()) +
                ", the file holds " + std::to_string(held));
}

// MetaIO opens a single data file as named, else with .gz or .Z appended (then compressed).
DataPiece single_file(const std::string& header, const std::string& reference, bool allow) {
    DataPiece piece{.file = {}, .reference = reference, .what = "its voxels"};
    for (const char* suffix : {"", ".gz", ".Z"}) {
        const fs::path file = confined_data_file(header, reference + suffix, allow);
        if (!fs::exists(file)) continue;
        piece.file = resolve_data_file(header, reference + suffix, allow);
        piece.compressed = *suffix != '\0';
        return piece;
    }
    resolve_data_file(header, reference, allow);  // throws: missing
    return piece;
}

std::vector<DataPiece> pieces_of(const std::string& header, const MetaImageData& data,
                                 const MetaImageVoxels& voxels, bool allow) {
    const std::uint64_t bytes =
        static_cast<std::uint64_t>(data.voxels_per_file) * voxels.voxel_bytes;
    const std::uint64_t skipped = voxels.header_size > 0 ? std::uint64_t(voxels.header_size) : 0;
    if (data.kind == MetaImageData::Kind::Local)
        return {{.file = header,
                 .reference = "LOCAL",
                 .what = "its voxels",
                 .offset = data.data_offset,
                 .bytes = bytes,
                 .compressed = data.compressed,
                 .compressed_size = data.compressed_size.value_or(0)}};
    if (data.kind == MetaImageData::Kind::File) {
        DataPiece piece = single_file(header, data.files.front(), allow);
        piece.bytes = bytes;
        piece.compressed = piece.compressed || data.compressed;
        piece.offset = piece.compressed ? 0 : skipped;
        piece.compressed_size = data.compressed_size.value_or(0);
        return {piece};
    }
    std::vector<DataPiece> pieces;
    for (std::size_t i = 0; i < data.files.size(); ++i)
        pieces.push_back({.file = resolve_data_file(header, data.files[i], allow,
                                                    "slice " + std::to_string(i) + "'s data file"),
                          .reference = data.files[i],
                          .what = "slice " + std::to_string(i),
                          .offset = data.compressed ? 0 : skipped,
                          .bytes = bytes,
                          .compressed = data.compressed});
    return pieces;
}

}  // namespace

void check_metaimage_files(const std::string& header_path, const MetaImageVoxels& voxels,
                           bool allow_outside_data_files) {
    const MetaImageData data = read_header(header_path, voxels.dims);
    const std::vector<DataPiece> pieces =
        pieces_of(header_path, data, voxels, allow_outside_data_files);
    if (!voxels.binary) return;  // ASCII voxels: MetaIO parses text, no byte count to compare
    for (const DataPiece& piece : pieces) {
        if (voxels.header_size == -1 && !piece.compressed) {
            const std::uintmax_t held = fs::file_size(piece.file);
            if (held < piece.bytes)
                throw VolumeError(header_path, "truncated: " + where(piece) + " needs " +
                                                   std::to_string(piece.bytes) +
                                                   " bytes, the file holds " +
                                                   std::to_string(held));
            continue;
        }
        check_piece(header_path, piece);
    }
}

}  // namespace volpaint
