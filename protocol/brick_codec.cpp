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

EncodedBrick BrickEncoder::encode(std::span<const std::uint8_t> raw, bool compress) {
    EncodedBrick out;
    if (compressor_ && compress) {
        const std::size_t worth = raw.size() - raw.size() / 8;
        out.data.resize(worth);
        const std::size_t n = libdeflate_deflate_compress(compressor_.get(), raw.data(), raw.size(),
                                                          out.data.data(), out.data.size());
        if (n > 0) {  // 0: it did not fit in `worth` bytes
            out.data.resize(n);
            out.encoding = BrickEncoding::Deflate;
            return out;
        }
    }
    out.data.assign(raw.begin(), raw.end());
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
        throw ProtocolError(ErrorCode::BadPayload,
                            "BRICK's DEFLATE data " +
                                std::string(r == LIBDEFLATE_INSUFFICIENT_SPACE
                                                ? "inflates to more than"
                                            : r == LIBDEFLATE_SUCCESS ? "inflates to less than"
                                                                      : "is broken; its box holds") +
                                " " + std::to_string(expected) + " bytes");
    return out;
}

}  // namespace volpaint::protocol
