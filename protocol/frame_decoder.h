#pragma once
// Cuts a byte stream into frames. Feed it whatever the socket gave, then take frames until none
// is complete. It checks what a frame alone can prove wrong (magic, length, CRC) and throws
// ProtocolError at the first bad byte; the type and the version are the session's business, so a
// peer of another version still gets a readable answer.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "protocol/frame.h"

namespace volpaint::protocol {

class FrameDecoder {
  public:
    explicit FrameDecoder(std::size_t max_payload = kMaxPayloadBytes);

    void feed(std::span<const std::uint8_t> bytes);
    // The next complete frame, or nothing until more bytes arrive. Throws ProtocolError.
    std::optional<Frame> next();
    // True when a frame has started but not finished: the stream may not end here.
    bool mid_frame() const { return buffered() > 0; }
    std::size_t buffered() const { return buffer_.size() - start_; }

  private:
    void check_header() const;
    std::size_t max_payload_;
    std::vector<std::uint8_t> buffer_;
    std::size_t start_ = 0;  // consumed bytes at the front, dropped in batches
};

}  // namespace volpaint::protocol
