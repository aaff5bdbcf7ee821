#pragma once
// A brick's voxels as they travel: raw DEFLATE (libdeflate) where that pays, else as they are.
// The encoder belongs to the server thread and the decoder to one client connection: each keeps
// its libdeflate state, so no brick allocates one.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "protocol/brick_messages.h"

struct libdeflate_compressor;
struct libdeflate_decompressor;

namespace volpaint::protocol {

struct EncodedBrick {
    BrickEncoding encoding = BrickEncoding::Raw;
    std::vector<std::uint8_t> data;
};

class BrickEncoder {
  public:
    // level: libdeflate's 1 (fastest) .. 12; 0 never compresses.
    explicit BrickEncoder(int level);
    ~BrickEncoder();
    BrickEncoder(BrickEncoder&&) noexcept;
    BrickEncoder& operator=(BrickEncoder&&) noexcept;
    // Deflated when `compress` and that saves at least an eighth of the bytes (noisy voxels
    // barely shrink, and then the receiver's inflate would cost time for nothing); else raw.
    EncodedBrick encode(std::span<const std::uint8_t> raw, bool compress = true);

  private:
    struct Free {
        void operator()(libdeflate_compressor* c) const;
    };
    std::unique_ptr<libdeflate_compressor, Free> compressor_;
};

class BrickDecoder {
  public:
    BrickDecoder();
    ~BrickDecoder();
    BrickDecoder(BrickDecoder&&) noexcept;
    BrickDecoder& operator=(BrickDecoder&&) noexcept;
    // Exactly `expected` bytes, or ProtocolError (bad_payload) naming what did not fit: a raw
    // brick of another size, a DEFLATE stream that is broken or inflates to more or less.
    std::vector<std::uint8_t> decode(BrickEncoding encoding, std::span<const std::uint8_t> data,
                                     std::size_t expected);

  private:
    struct Free {
        void operator()(libdeflate_decompressor* d) const;
    };
    std::unique_ptr<libdeflate_decompressor, Free> decompressor_;
};

}  // namespace volpaint::protocol
