#pragma once
// A brick's voxels as they travel: raw DEFLATE (libdeflate) where that pays, else as they are.
// The encoder belongs to the server thread and the decoder to one client connection: each keeps
// its libdeflate state, so no brick allocates one.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "protocol/brick_messages.h"

struct libdeflate_compressor;
struct libdeflate_decompressor;

namespace volpaint::protocol {

class BrickEncoder {
  public:
    // level: libdeflate's 1 (fastest) .. 12; 0 never compresses.
    explicit BrickEncoder(int level);
    ~BrickEncoder();
    BrickEncoder(BrickEncoder&&) noexcept;
    BrickEncoder& operator=(BrickEncoder&&) noexcept;
    // The raw DEFLATE of the voxels when that saves at least an eighth of their bytes (noisy
    // voxels barely shrink, and then the receiver's inflate would cost time for nothing);
    // nothing when it does not, or with level 0 (then they travel as they are).
    std::optional<std::vector<std::uint8_t>> deflate(std::span<const std::uint8_t> raw);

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
