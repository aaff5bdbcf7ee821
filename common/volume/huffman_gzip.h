#pragma once
// A gzip member whose DEFLATE blocks hold literals only, each block with its own Huffman code
// (RFC 1951 dynamic blocks, no matches). For float32 voxels, whose low bytes are noise, searching
// for matches buys nothing: zlib's and libdeflate's best both leave about 0.90 of a probability
// volume, as does this (0.908 on Colin27's), at about three times libdeflate's fastest speed. Any
// inflater reads it (zlib, gzip, nibabel).
#include <cstdint>
#include <span>
#include <vector>

namespace volpaint {

std::vector<std::uint8_t> huffman_only_gzip_member(std::span<const std::uint8_t> bytes);

// Bits per byte the block's own Huffman code would need (Shannon's bound of the byte histogram):
// what deciding between literals only and a match search looks at.
double byte_entropy_bits(std::span<const std::uint8_t> bytes);

}  // namespace volpaint
