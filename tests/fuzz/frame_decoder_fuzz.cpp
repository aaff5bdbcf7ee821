// libFuzzer target: arbitrary bytes through the frame decoder (fed in pieces whose size the first
// byte picks) and every decoded frame through every message decoder. Anything but a clean
// ProtocolError (a crash, a sanitizer report, another exception) is a bug.
// Build (from the repo root): see protocol/README.md, section "Fuzzing".
#include <cstddef>
#include <cstdint>
#include <span>

#include "protocol/brick_messages.h"
#include "protocol/frame_decoder.h"
#include "protocol/messages.h"
#include "protocol/source_description.h"

namespace {

using namespace volpaint::protocol;

template <typename Decode>
void try_decode(const Frame& frame, Decode decode) {
    try {
        decode(frame);
    } catch (const ProtocolError&) {
    }
}

void decode_everything(const Frame& f) {
    try_decode(f, [](const Frame& x) { decode_hello(x); });
    try_decode(f, [](const Frame& x) { decode_welcome(x); });
    try_decode(f, [](const Frame& x) { decode_scene(x); });
    try_decode(f, [](const Frame& x) { decode_get_weights(x); });
    try_decode(f, [](const Frame& x) { decode_not_modified(x); });
    try_decode(f, [](const Frame& x) { decode_error(x); });
    try_decode(f, [](const Frame& x) { decode_volume_request(x); });
    try_decode(f, [](const Frame& x) {
        const auto chunk = decode_volume_chunk(x);
        if (chunk.offset + chunk.bytes.size() > chunk.total) __builtin_trap();
    });
    try_decode(f, [](const Frame& x) {
        const auto source = decode_source(x);
        if (source.layout.levels.size() > kMaxSourceLevels) __builtin_trap();
        for (int k = 0; k < int(source.layout.levels.size()); ++k)
            if (source.brick_bytes(k, 0) > kMaxBrickBytes) __builtin_trap();
    });
    try_decode(f, [](const Frame& x) {
        if (decode_brick_request(x).bricks.size() > kMaxBricksPerRequest) __builtin_trap();
    });
    try_decode(f, [](const Frame& x) { decode_brick(x); });
    try_decode(f, [](const Frame& x) {
        for (const auto& set : decode_weights(x).sets)
            if (!set.shape_ok()) __builtin_trap();
    });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::size_t piece = std::size_t(data[0] % 64) + 1;
    const std::span<const std::uint8_t> bytes(data + 1, size - 1);
    // Small maximum so length-limit paths are reached; the CRC is still checked on every frame.
    FrameDecoder decoder(kMaxClientPayloadBytes);
    try {
        for (std::size_t at = 0; at < bytes.size(); at += piece) {
            decoder.feed(bytes.subspan(at, std::min(piece, bytes.size() - at)));
            while (auto frame = decoder.next()) decode_everything(*frame);
        }
    } catch (const ProtocolError&) {
    }
    // The same bytes with each frame's CRC trusted: fuzz the payload decoders directly.
    Frame raw{
        kProtocolVersion, static_cast<MessageType>(data[0] % 12), {bytes.begin(), bytes.end()}};
    decode_everything(raw);
    return 0;
}
