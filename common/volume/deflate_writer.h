#pragma once
// gzip for exported volumes, fast: the bytes are cut into pieces and each piece becomes an
// independent gzip member, compressed on every core. RFC 1952 lets a file be several members one
// after another, and zlib, gzip(1), nibabel and the project's own reader inflate them as one
// stream. A piece whose bytes repeat (a label map) gets libdeflate's match search (this file is
// the only one that knows the library); one of float noise gets literals only (zlib's
// Z_HUFFMAN_ONLY), within 1 % of the size, over twice as fast. A single zlib stream of a 512^3
// float32 volume took 40 to 70 s on the project's VM.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace volpaint {

struct GzipOptions {
    // libdeflate's 1..12 for pieces whose bytes repeat; 1 is its fastest, and within 1 % of
    // zlib's 6 in size on probability and label volumes.
    int level = 1;
    // Input bytes per member: small enough to spread over the cores and report progress, large
    // enough that the 32 KiB window each member starts without costs nothing measurable.
    std::size_t member_bytes = std::size_t{4} << 20;
    int threads = 0;  // 0: one per hardware thread
};

// Called on the calling thread with the fraction (0..1] of the input compressed so far.
using CompressionProgress = std::function<void(double fraction)>;

// Receives the members in file order, on the calling thread, each as soon as it and all before
// it are done: the caller writes them while the rest are compressed, and they need not all be
// held at once.
using MemberSink = std::function<void(std::span<const std::uint8_t> member)>;

// Compresses `bytes` into gzip members handed to `sink`; written one after another they are one
// .gz file. `name` (the file being written) names errors. An exception from `sink` stops the
// compression and propagates.
void gzip_members(std::span<const std::uint8_t> bytes, const std::string& name,
                  const GzipOptions& options, const MemberSink& sink,
                  const CompressionProgress& progress = {});

// The same members, all returned at once.
std::vector<std::vector<std::uint8_t>> gzip_members(std::span<const std::uint8_t> bytes,
                                                    const std::string& name,
                                                    const GzipOptions& options = {});

}  // namespace volpaint
