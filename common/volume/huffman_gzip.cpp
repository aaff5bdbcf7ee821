#include "common/volume/huffman_gzip.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace volpaint {

namespace {

constexpr int kSymbols = 257;  // the 256 byte values, then end-of-block
constexpr int kEndOfBlock = 256;
constexpr int kMaxLiteralBits = 15;    // RFC 1951's limit for literal/length codes
constexpr int kMaxCodeLengthBits = 7;  // and for the code that sends the code lengths
// Each block gets a code of its own, so the code follows the data's changes (background, then
// tissue) at a header of about 150 bytes per block. On Colin27's probability: 16 KiB blocks
// leave 0.904 of the input (as zlib's Huffman-only mode), 32 KiB 0.908, 256 KiB 0.921; the
// smaller the block, the more time goes on building codes.
constexpr std::size_t kBlockBytes = 32 * 1024;
// RFC 1951 3.2.7: the order in which the code-length code's lengths are sent.
constexpr std::array<int, 19> kCodeLengthOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                  11, 4,  12, 3, 13, 2, 14, 1, 15};

// LSB-first bit packing into a buffer sized beforehand with 8 spare bytes at its end: every flush
// stores 8 bytes and keeps the bits of the last, partial byte, so the data loop needs no branch.
class BitWriter {
  public:
    explicit BitWriter(std::vector<std::uint8_t>& out, std::size_t at) : out_(out), at_(at) {}

    // Appends `count` <= 16 bits; at most three calls between flushes (3 x 15 + 7 < 64).
    void add(std::uint32_t bits, int count) {
        buffer_ |= std::uint64_t{bits} << filled_;
        filled_ += count;
    }
    void flush() {
        std::memcpy(out_.data() + at_, &buffer_, 8);  // x86-64: little-endian, as DEFLATE
        at_ += static_cast<std::size_t>(filled_ >> 3);
        buffer_ >>= filled_ & ~7;
        filled_ &= 7;
    }
    void put(std::uint32_t bits, int count) {
        add(bits, count);
        flush();
    }
    // The last byte padded with zero bits; returns the end of the written bytes.
    std::size_t finish() {
        flush();
        return at_ + (filled_ > 0 ? 1 : 0);
    }

  private:
    std::vector<std::uint8_t>& out_;
    std::size_t at_;
    std::uint64_t buffer_ = 0;
    int filled_ = 0;
};

// Huffman code lengths for `freq`, none longer than `max_bits`. The two-queue construction on
// symbols sorted by count needs no allocation (a code is built for every 32 KiB). Too long a code
// (very skewed counts) makes the counts flatter and the code is built again.
template <std::size_t N>
std::array<std::uint8_t, N> code_lengths(std::array<std::uint32_t, N> freq, int max_bits) {
    for (;;) {
        std::array<int, N> symbol{};  // of each leaf, leaves in rising count
        int leaves = 0;
        for (std::size_t s = 0; s < N; ++s)
            if (freq[s] > 0) symbol[leaves++] = static_cast<int>(s);
        std::sort(symbol.begin(), symbol.begin() + leaves,
                  [&freq](int a, int b) { return freq[a] < freq[b]; });
        // Nodes 0..leaves-1 are the leaves, the rest are made in rising weight, so the lightest
        // of either queue is always at its front; each node's parent comes after it.
        std::array<std::uint64_t, 2 * N> weight{};
        std::array<int, 2 * N> parent{};
        for (int i = 0; i < leaves; ++i) weight[i] = freq[symbol[i]];
        int next_leaf = 0, next_inner = leaves, made = leaves;
        const auto lightest = [&] {
            if (next_leaf < leaves &&
                (next_inner == made || weight[next_leaf] <= weight[next_inner]))
                return next_leaf++;
            return next_inner++;
        };
        while (made < 2 * leaves - 1) {
            const int a = lightest(), b = lightest();
            weight[made] = weight[a] + weight[b];
            parent[a] = parent[b] = made++;
        }
        std::array<int, 2 * N> depth{};  // the root, made last, has depth 0
        for (int n = made - 2; n >= 0; --n) depth[n] = depth[parent[n]] + 1;
        std::array<std::uint8_t, N> lengths{};
        bool fits = true;
        for (int i = 0; i < leaves; ++i) {
            fits &= depth[i] <= max_bits;
            lengths[symbol[i]] = static_cast<std::uint8_t>(std::max(depth[i], 1));
        }
        if (fits) return lengths;
        for (auto& f : freq)
            if (f > 0) f = (f + 1) / 2;
    }
}

struct Code {
    std::uint16_t bits = 0;  // already reversed: DEFLATE sends Huffman codes MSB first
    std::uint8_t length = 0;
};

std::uint16_t reversed(std::uint32_t code, int length) {
    std::uint32_t r = 0;
    for (int i = 0; i < length; ++i) r |= ((code >> i) & 1u) << (length - 1 - i);
    return static_cast<std::uint16_t>(r);
}

// The canonical code of RFC 1951 3.2.2 for these lengths.
template <std::size_t N>
std::array<Code, N> canonical_codes(const std::array<std::uint8_t, N>& lengths) {
    std::array<std::uint32_t, 17> count{}, next{};
    for (const auto l : lengths) ++count[l];
    count[0] = 0;
    for (int bits = 1, code = 0; bits <= 16; ++bits) {
        code = (code + static_cast<int>(count[bits - 1])) << 1;
        next[bits] = static_cast<std::uint32_t>(code);
    }
    std::array<Code, N> codes{};
    for (std::size_t s = 0; s < N; ++s)
        if (lengths[s] > 0) codes[s] = {reversed(next[lengths[s]]++, lengths[s]), lengths[s]};
    return codes;
}

std::array<std::uint32_t, kSymbols> histogram(std::span<const std::uint8_t> bytes) {
    // Four tables, so that runs of one byte value do not wait on one counter.
    std::array<std::array<std::uint32_t, 256>, 4> partial{};
    std::size_t i = 0;
    for (; i + 4 <= bytes.size(); i += 4)
        for (int k = 0; k < 4; ++k) ++partial[k][bytes[i + k]];
    for (; i < bytes.size(); ++i) ++partial[0][bytes[i]];
    std::array<std::uint32_t, kSymbols> freq{};
    for (int b = 0; b < 256; ++b)
        freq[b] = partial[0][b] + partial[1][b] + partial[2][b] + partial[3][b];
    freq[kEndOfBlock] = 1;
    // At least two symbols, so that the code is complete (what strict inflaters ask).
    if (std::count_if(freq.begin(), freq.end(), [](auto f) { return f > 0; }) < 2) freq[0] += 1;
    return freq;
}

// The header of a dynamic block (RFC 1951 3.2.7): 257 literal/length codes, the last being
// end-of-block, and two unused distance codes of one bit (a complete code, which every inflater
// accepts), their lengths sent through a code-length code without run-length symbols.
void put_block_header(BitWriter& out, const std::array<std::uint8_t, kSymbols>& lengths,
                      bool last) {
    std::array<std::uint8_t, kSymbols + 2> all{};
    std::copy(lengths.begin(), lengths.end(), all.begin());
    all[kSymbols] = all[kSymbols + 1] = 1;
    std::array<std::uint32_t, 19> freq{};
    for (const auto l : all) ++freq[l];
    if (std::count_if(freq.begin(), freq.end(), [](auto f) { return f > 0; }) < 2) freq[0] += 1;
    const auto cl_lengths = code_lengths(freq, kMaxCodeLengthBits);
    const auto cl_codes = canonical_codes(cl_lengths);
    int sent = 19;
    while (sent > 4 && cl_lengths[kCodeLengthOrder[sent - 1]] == 0) --sent;

    out.put(last ? 1 : 0, 1);
    out.put(2, 2);                                     // dynamic Huffman
    out.put(kSymbols - 257, 5);                        // HLIT
    out.put(1, 5);                                     // HDIST: two distance codes
    out.put(static_cast<std::uint32_t>(sent - 4), 4);  // HCLEN
    for (int i = 0; i < sent; ++i) out.put(cl_lengths[kCodeLengthOrder[i]], 3);
    for (const auto l : all) out.put(cl_codes[l].bits, cl_codes[l].length);
}

void put_block(BitWriter& out, std::span<const std::uint8_t> bytes, bool last) {
    const auto lengths = code_lengths(histogram(bytes), kMaxLiteralBits);
    const auto codes = canonical_codes(lengths);
    put_block_header(out, lengths, last);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {  // three codes fill at most 45 bits
        for (std::size_t k = i; k < i + 3; ++k)
            out.add(codes[bytes[k]].bits, codes[bytes[k]].length);
        out.flush();
    }
    for (; i < bytes.size(); ++i) out.put(codes[bytes[i]].bits, codes[bytes[i]].length);
    out.put(codes[kEndOfBlock].bits, codes[kEndOfBlock].length);
}

void put_le32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

}  // namespace

std::vector<std::uint8_t> huffman_only_gzip_member(std::span<const std::uint8_t> bytes) {
    constexpr std::size_t kHeader = 10, kTrailer = 8, kBlockHeaderBound = 300;
    const std::size_t blocks =
        std::max<std::size_t>(1, (bytes.size() + kBlockBytes - 1) / kBlockBytes);
    // Worst case: every byte at the longest code, a header per block, and the writer's 4-byte
    // stores past the end.
    std::vector<std::uint8_t> out(kHeader + bytes.size() * kMaxLiteralBits / 8 +
                                  blocks * kBlockHeaderBound + kTrailer + 8);
    const std::uint8_t header[kHeader] = {0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 3};  // deflate, Unix
    std::copy(std::begin(header), std::end(header), out.begin());
    BitWriter bits(out, kHeader);
    for (std::size_t b = 0; b < blocks; ++b) {
        const std::size_t begin = std::min(bytes.size(), b * kBlockBytes);
        const std::size_t end = std::min(bytes.size(), begin + kBlockBytes);
        put_block(bits, bytes.subspan(begin, end - begin), b + 1 == blocks);
    }
    std::size_t at = bits.finish();
    put_le32(out, at, static_cast<std::uint32_t>(crc32_z(0, bytes.data(), bytes.size())));
    put_le32(out, at + 4, static_cast<std::uint32_t>(bytes.size()));  // ISIZE: modulo 2^32
    out.resize(at + kTrailer);
    return out;
}

double byte_entropy_bits(std::span<const std::uint8_t> bytes) {
    if (bytes.empty()) return 0;
    const auto freq = histogram(bytes);
    double bits = 0;
    for (int b = 0; b < 256; ++b)
        if (freq[b] > 0) {
            const double p = double(freq[b]) / double(bytes.size());
            bits -= p * std::log2(p);
        }
    return bits;
}

}  // namespace volpaint
