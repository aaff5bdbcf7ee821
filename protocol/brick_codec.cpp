#include "protocol/brick_codec.h"

#include <stdexcept>
#include <string>

#include <libdeflate.h>

#include "protocol/frame.h"

namespace volpaint::protocol {

void BrickEncoder::Free::operator()(libdeflate_compressor* c) const {
    libdeflate_free_compressor(c);
}
void BrickDecoder::Free::operator()(libdeflate_decompressor* d) const {
    libdeflate_free_decompressor(d);
}

BrickEncoder::BrickEncoder(int level) {
    if (level <= 0) return;
    compressor_.reset(libdeflate_alloc_compressor(level));
    if (!compressor_)
        throw std::invalid_argument("brick compression level " + std::to_string(level) +
                                    " is not libdeflate's 1..12");
}
BrickEncoder::~BrickEncoder() = default;
BrickEncoder::BrickEncoder(BrickEncoder&&) noexcept = default;
BrickEncoder& BrickEncoder::operator=(BrickEncoder&&) noexcept = default;

std::optional<std::vector<std::uint8_t>> BrickEncoder::deflate(std::span<const std::uint8_t> raw) {
    if (!compressor_) return std::nullopt;
    std::vector<std::uint8_t> out(raw.size() - raw.size() / 8);
    const std::size_t n = libdeflate_deflate_compress(compressor_.get(), raw.data(), raw.size(),
                                                      out.data(), out.size());
    if (n == 0) return std::nullopt;  // it did not fit in seven eighths
    out.resize(n);
    return out;
}

BrickDecoder::BrickDecoder() : decompressor_(libdeflate_alloc_decompressor()) {
    if (!decompressor_) throw std::bad_alloc();
}
BrickDecoder::~BrickDecoder() = default;
BrickDecoder::BrickDecoder(BrickDecoder&&) noexcept = default;
BrickDecoder& BrickDecoder::operator=(BrickDecoder&&) noexcept = default;

std::vector<std::uint8_t> BrickDecoder::decode(BrickEncoding encoding,
                                               std::span<const std::uint8_t> data,
                                               std::size_t expected) {
    if (encoding == BrickEncoding::Raw) {
        if (data.size() != expected)
            throw ProtocolError(ErrorCode::BadPayload,
                                "BRICK holds " + std::to_string(data.size()) +
                                    " raw bytes, its box holds " + std::to_string(expected));
        return {data.begin(), data.end()};
    }
    std::vector<std::uint8_t> out(expected);
    std::size_t got = 0;
    const auto r = libdeflate_deflate_decompress(decompressor_.get(), data.data(), data.size(),
                                                 out.data(), out.size(), &got);
    if (r != LIBDEFLATE_SUCCESS || got != expected)
        throw ProtocolError(
            ErrorCode::BadPayload,
            "BRICK's DEFLATE data " +
                std::string(r == LIBDEFLATE_INSUFFICIENT_SPACE ? "inflates to more than"
                            : r == LIBDEFLATE_SUCCESS          ? "inflates to less than"
                                                               : "is broken; its box holds") +
                " " + std::to_string(expected) + " bytes");
    return out;
}

}  // namespace volpaint::protocol
