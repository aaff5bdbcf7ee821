// The wire format without sockets: frames, every message's codec, limits, sizes.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/volume/volume_hash.h"
#include "protocol/endpoint.h"
#include "protocol/frame_decoder.h"
#include "protocol/messages.h"
#include "protocol/token.h"
#include "protocol_test_support.h"

namespace volpaint::protocol {
namespace {

using testing::make_scene;
using testing::make_weights;

Frame decode_one(const std::vector<std::uint8_t>& bytes) {
    FrameDecoder d;
    d.feed(bytes);
    auto f = d.next();
    EXPECT_TRUE(f.has_value());
    EXPECT_FALSE(d.next().has_value());
    return f ? *f : Frame{};
}

ErrorCode decode_error_code(const std::vector<std::uint8_t>& bytes,
                            std::size_t max = kMaxPayloadBytes) {
    FrameDecoder d(max);
    try {
        d.feed(bytes);
        while (d.next()) {
        }
    } catch (const ProtocolError& e) {
        return e.code();
    }
    ADD_FAILURE() << "no ProtocolError";
    return ErrorCode::Remote;
}

TEST(ProtocolFrame, HeaderLayoutIsLittleEndianAsSpecified) {
    const std::vector<std::uint8_t> payload{1, 2, 3};
    const auto f = encode_frame(MessageType::Weights, payload);
    ASSERT_EQ(f.size(), kHeaderBytes + 3);
    EXPECT_EQ(std::string(f.begin(), f.begin() + 4), "VPWF");
    EXPECT_EQ(f[4], 3);  // version 3
    EXPECT_EQ(f[5], 0);
    EXPECT_EQ(f[6], 4);  // WEIGHTS
    EXPECT_EQ(f[8], 3);  // length
    const std::uint32_t crc = crc32(payload);
    EXPECT_EQ(f[12] | (f[13] << 8) | (f[14] << 16) | (std::uint32_t(f[15]) << 24), crc);
    EXPECT_EQ(crc32(std::vector<std::uint8_t>{'1', '2', '3', '4', '5', '6', '7', '8', '9'}),
              0xCBF43926u);  // the standard CRC-32 check value
}

TEST(ProtocolFrame, DecoderReassemblesFramesFedOneByteAtATime) {
    auto a = encode_get_weights(7);
    const auto b = encode(ErrorMessage{"x", "y", false});
    a.insert(a.end(), b.begin(), b.end());
    FrameDecoder d;
    std::vector<Frame> frames;
    for (auto byte : a) {
        d.feed(std::span(&byte, 1));
        while (auto f = d.next()) frames.push_back(*f);
    }
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(decode_get_weights(frames[0]), 7u);
    EXPECT_EQ(decode_error(frames[1]).reason, "y");
    EXPECT_FALSE(d.mid_frame());
}

TEST(ProtocolFrame, DecoderRejectsBadMagicCrcAndLength) {
    auto frame = encode_get_weights(1);
    auto magic = frame;
    magic[0] = 'X';
    EXPECT_EQ(decode_error_code(magic), ErrorCode::BadMagic);
    EXPECT_EQ(decode_error_code({'G', 'E', 'T', ' '}), ErrorCode::BadMagic);
    auto crc = frame;
    crc.back() ^= 0x40;
    EXPECT_EQ(decode_error_code(crc), ErrorCode::BadCrc);
    auto length = encode_header(MessageType::Weights, kMaxClientPayloadBytes + 1, 0);
    EXPECT_EQ(decode_error_code({length.begin(), length.end()}, kMaxClientPayloadBytes),
              ErrorCode::FrameTooLarge);
    // The cap holds even for a receiver that asks for more.
    auto huge = encode_header(MessageType::Weights, kMaxPayloadBytes + 1, 0);
    EXPECT_EQ(decode_error_code({huge.begin(), huge.end()}, ~std::size_t(0)),
              ErrorCode::FrameTooLarge);
}

TEST(ProtocolFrame, EveryMessageRoundTrips) {
    const Hello hello{"renderer-7", "s3cret"};
    const auto h = decode_hello(decode_one(encode(hello)));
    EXPECT_EQ(h.client, hello.client);
    EXPECT_EQ(h.token, hello.token);
    EXPECT_TRUE(decode_welcome(decode_one(encode(Welcome{"t", true}))).token_required);

    VolumeIdentity id{{181, 217, 181}, {1, 1, 1.5f}, 1, "uint8", 0xfeedfacecafebeefULL};
    const Scene scene = make_scene(12, id);
    EXPECT_EQ(decode_scene(decode_one(encode(scene))), scene);

    EXPECT_EQ(decode_get_weights(decode_one(encode_get_weights(42))), 42u);
    const WeightsMessage w{9, {make_weights(1, 5), make_weights(2, 3, 42, 8)}};
    const auto w2 = decode_weights(decode_one(encode(w)));
    EXPECT_EQ(w2.generation, 9u);
    EXPECT_EQ(w2.sets, w.sets);
    EXPECT_EQ(decode_not_modified(decode_one(encode_not_modified(77))), 77u);
    const auto e = decode_error(decode_one(encode(ErrorMessage{"bad_crc", "why", false})));
    EXPECT_EQ(e.code, "bad_crc");
    EXPECT_FALSE(e.fatal);
    const auto r = decode_volume_request(decode_one(encode(VolumeRequest{1, 2, 3})));
    EXPECT_EQ(r.hash, 1u);
    EXPECT_EQ(r.offset, 2u);
    EXPECT_EQ(r.length, 3u);
    const std::vector<std::uint8_t> bytes{9, 8, 7, 6};
    const auto chunk_frame = decode_one(encode(VolumeChunk{5, 10, 20, bytes}));
    const auto c = decode_volume_chunk(chunk_frame);
    EXPECT_EQ(c.hash, 5u);
    EXPECT_EQ(c.offset, 10u);
    EXPECT_EQ(c.total, 20u);
    EXPECT_EQ(std::vector<std::uint8_t>(c.bytes.begin(), c.bytes.end()), bytes);
    // The split CRC the server uses for zero-copy chunks equals the whole-payload CRC.
    EXPECT_EQ(volume_chunk_crc(VolumeChunk{5, 10, 20, bytes}), crc32(chunk_frame.payload));
}

TEST(ProtocolFrame, DecodersRejectLiesInsteadOfTrustingCounts) {
    auto weights = decode_one(encode(WeightsMessage{1, {make_weights(1, 1)}}));
    auto truncated = weights;
    truncated.payload.pop_back();
    EXPECT_THROW(decode_weights(truncated), ProtocolError);
    auto extra = weights;
    extra.payload.push_back(0);
    EXPECT_THROW(decode_weights(extra), ProtocolError);
    auto many = weights;
    many.payload[8] = 0xff;  // material count
    many.payload[9] = 0xff;
    EXPECT_THROW(decode_weights(many), ProtocolError);
    auto nan = make_weights(1, 1);
    nan.w2[3] = std::nanf("");
    EXPECT_THROW(nan.validate(), std::invalid_argument);
    Frame junk{kProtocolVersion, MessageType::Scene, {'{', '"'}};
    EXPECT_THROW(decode_scene(junk), ProtocolError);
    Frame not_object{kProtocolVersion, MessageType::Hello, {'4', '2'}};
    EXPECT_THROW(decode_hello(not_object), ProtocolError);
    const auto outside = decode_one(encode(VolumeChunk{1, 19, 20, std::vector<std::uint8_t>(2)}));
    EXPECT_THROW(decode_volume_chunk(outside), ProtocolError);
    EXPECT_THROW(decode_get_weights(decode_one(encode_not_modified(1))), ProtocolError);
}

// float16 would halve the frame; this measures what it would cost on an 11-8-1 network with
// normalisation folded in (raw inputs 0..255), to back the decision not to offer it.
float float16_output_error(const WeightSet& w) {
    const auto to_half = [](std::vector<float> v) {
        for (float& x : v) x = float(static_cast<_Float16>(x));
        return v;
    };
    WeightSet h = w;
    h.w1 = to_half(w.w1);
    h.b1 = to_half(w.b1);
    h.w2 = to_half(w.w2);
    h.b2 = float(static_cast<_Float16>(w.b2));
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> raw(0, 255);
    float worst = 0;
    for (int i = 0; i < 10000; ++i) {
        std::vector<float> x(w.inputs);
        for (float& v : x) v = raw(rng);
        worst = std::max(worst, std::abs(w.evaluate(x) - h.evaluate(x)));
    }
    return worst;
}

TEST(ProtocolFrame, WeightsFramesFitTheirBudgets) {
    const auto scalar = encode(WeightsMessage{1, {make_weights(1, 1, 11, 8)}});
    const auto rgb = encode(WeightsMessage{1, {make_weights(1, 1, 42, 8)}});
    const auto three = encode(WeightsMessage{
        1, {make_weights(1, 1, 11, 8), make_weights(2, 1, 11, 8), make_weights(3, 1, 11, 8)}});
    std::printf(
        "WEIGHTS frame, header included: 11-8-1 %zu bytes, 42-8-1 %zu bytes, "
        "3 x 11-8-1 %zu bytes\n",
        scalar.size(), rgb.size(), three.size());
    EXPECT_LE(scalar.size(), 512u);
    EXPECT_LT(rgb.size(), 2048u);

    // A normalised network folded for raw inputs: mean 100, sigma 50 per input.
    WeightSet w = make_weights(1, 1, 11, 8);
    std::mt19937 rng(7);
    std::normal_distribution<float> n01(0, 1);
    for (int h = 0; h < w.hidden; ++h) {
        float bias = n01(rng);
        for (int i = 0; i < w.inputs; ++i) {
            const float wn = 2 * n01(rng);
            w.w1[h * w.inputs + i] = wn / 50;
            bias -= wn * 100 / 50;
        }
        w.b1[h] = bias;
        w.w2[h] = 3 * n01(rng);
    }
    const float err = float16_output_error(w);
    std::printf(
        "float16 weights (not offered) would change the output probability by up to "
        "%.4f\n",
        err);
    EXPECT_GT(err, 0.0f);  // it is not free
}

TEST(ProtocolEndpoint, ParsesHostPortAndNamesBadInput) {
    EXPECT_EQ(parse_host_port("127.0.0.1:47800").port, 47800);
    EXPECT_EQ(parse_host_port("trainer.lab:1").host, "trainer.lab");
    EXPECT_EQ(parse_host_port("[::1]:5").host, "::1");
    EXPECT_EQ(parse_host_port("[::1]:5").to_string(), "[::1]:5");
    EXPECT_EQ(parse_host_port("0.0.0.0:0").port, 0);
    for (const char* bad : {"127.0.0.1", ":80", "host:", "host:65536", "host:8x", "::1:80"}) {
        try {
            parse_host_port(bad);
            ADD_FAILURE() << bad;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
        }
    }
}

TEST(ProtocolToken, ComparesWholeTokens) {
    EXPECT_TRUE(tokens_equal("abc", "abc"));
    EXPECT_FALSE(tokens_equal("abc", "abd"));
    EXPECT_FALSE(tokens_equal("abc", "ab"));
    EXPECT_FALSE(tokens_equal("abc", "abcd"));
    EXPECT_FALSE(tokens_equal("abc", ""));
    EXPECT_TRUE(tokens_equal("", ""));
    // Bytes past a NUL count too: tokens are byte strings, not C strings.
    using std::string_view_literals::operator""sv;
    EXPECT_FALSE(tokens_equal("a\0c"sv, "a\0d"sv));
    EXPECT_TRUE(tokens_equal("a\0c"sv, "a\0c"sv));
}

}  // namespace
}  // namespace volpaint::protocol
