#include "protocol/frame_decoder.h"

#include <cstring>
#include <string>

namespace volpaint::protocol {

namespace {

std::uint16_t get16(const std::uint8_t* p) {
    return std::uint16_t(p[0] | (p[1] << 8));
}
std::uint32_t get32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
           (std::uint32_t(p[3]) << 24);
}

}  // namespace

FrameDecoder::FrameDecoder(std::size_t max_payload)
    : max_payload_(std::min(max_payload, kMaxPayloadBytes)) {}

void FrameDecoder::feed(std::span<const std::uint8_t> bytes) {
    if (start_ > 0 && start_ == buffer_.size()) {
        buffer_.clear();
        start_ = 0;
    }
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void FrameDecoder::check_header() const {
    const std::uint8_t* p = buffer_.data() + start_;
    const std::size_t have = buffered();
    // The magic is checked byte by byte as it arrives, so garbage fails fast.
    for (std::size_t i = 0; i < std::min<std::size_t>(have, 4); ++i)
        if (p[i] != kMagic[i])
            throw ProtocolError(ErrorCode::BadMagic, "bad magic: not a volpaint protocol frame");
    if (have < kHeaderBytes) return;
    const std::uint32_t length = get32(p + 8);
    if (length > max_payload_)
        throw ProtocolError(ErrorCode::FrameTooLarge,
                            "frame of " + std::to_string(length) + " payload bytes exceeds the " +
                                std::to_string(max_payload_) + "-byte maximum");
}

std::optional<Frame> FrameDecoder::next() {
    if (buffered() == 0) return std::nullopt;
    check_header();
    if (buffered() < kHeaderBytes) return std::nullopt;
    const std::uint8_t* p = buffer_.data() + start_;
    const std::uint32_t length = get32(p + 8);
    if (buffered() < kHeaderBytes + length) return std::nullopt;

    Frame frame;
    frame.version = get16(p + 4);
    frame.type = static_cast<MessageType>(get16(p + 6));
    frame.payload.assign(p + kHeaderBytes, p + kHeaderBytes + length);
    const std::uint32_t expected = get32(p + 12);
    const std::uint32_t actual = crc32(frame.payload);
    if (expected != actual)
        throw ProtocolError(ErrorCode::BadCrc, "payload CRC mismatch on a " +
                                                   to_string(frame.type) + " frame of " +
                                                   std::to_string(length) + " bytes");
    start_ += kHeaderBytes + length;
    // Drop consumed bytes once they dominate, so a long stream keeps the buffer small.
    if (start_ > (64u << 10) && start_ * 2 > buffer_.size()) {
        buffer_.erase(buffer_.begin(), buffer_.begin() + std::ptrdiff_t(start_));
        start_ = 0;
    }
    return frame;
}

}  // namespace volpaint::protocol
