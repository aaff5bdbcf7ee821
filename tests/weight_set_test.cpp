// WeightSet's two encodings and its one validator (common/learning/weight_set.h).
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/learning/weight_set.h"

namespace volpaint {
namespace {

WeightSet small_set() {
    WeightSet w;
    w.material_id = 0x01020304;
    w.version = 0x1122334455667788ULL;
    w.inputs = 2;
    w.hidden = 1;
    w.w1 = {1, 2};
    w.b1 = {3};
    w.w2 = {4};
    w.b2 = 5;
    return w;
}

std::vector<std::uint8_t> record(const WeightSet& w) {
    std::vector<std::uint8_t> out;
    encode_weight_set(w, out);
    return out;
}

WeightSet decoded(const std::vector<std::uint8_t>& bytes) {
    std::span<const std::uint8_t> in(bytes);
    return decode_weight_set(in);
}

// protocol/README.md: u32 id, u64 version, u16 inputs, u16 hidden, float32 w1, b1, w2, b2 (the
// layout of session format 2), then float32 box lo[3], hi[3].
const std::vector<std::uint8_t> kRecordWithoutBox = {
    0x04, 0x03, 0x02, 0x01,                          // material id
    0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11,  // version
    0x02, 0x00, 0x01, 0x00,                          // inputs, hidden
    0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x00, 0x40,  // w1 = 1, 2
    0x00, 0x00, 0x40, 0x40,                          // b1 = 3
    0x00, 0x00, 0x80, 0x40,                          // w2 = 4
    0x00, 0x00, 0xa0, 0x40};                         // b2 = 5

TEST(WeightSet, BinaryRecordIsTheDocumentedLittleEndianLayout) {
    WeightSet boxed = small_set();
    boxed.box = {{0.5f, 0.0f, 0.25f}, {1.0f, 0.5f, 0.75f}};
    std::vector<std::uint8_t> expected = kRecordWithoutBox;
    const std::vector<std::uint8_t> box = {
        0x00, 0x00, 0x00, 0x3f, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3e,   // lo
        0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x00, 0x3f, 0x00, 0x00, 0x40, 0x3f};  // hi
    expected.insert(expected.end(), box.begin(), box.end());
    EXPECT_EQ(record(boxed), expected);
    EXPECT_EQ(weight_set_record_bytes(boxed), expected.size());
    EXPECT_EQ(decoded(expected), boxed);
}

// A record of a session written before the position box is read as one that clamps nothing.
TEST(WeightSet, ARecordWithoutABoxReadsAsTheWholeVolume) {
    std::span<const std::uint8_t> in(kRecordWithoutBox);
    const WeightSet w = decode_weight_set(in, WeightRecordLayout::WithoutBox);
    EXPECT_EQ(w, small_set());
    EXPECT_EQ(w.box, PositionBox{});
    EXPECT_TRUE(in.empty());
    // Read as today's layout, the same bytes are cut short, and say so.
    std::span<const std::uint8_t> again(kRecordWithoutBox);
    EXPECT_THROW(decode_weight_set(again), std::invalid_argument);
}

// The box is checked like every weight: inverted, past [0, 1] or NaN is refused everywhere.
TEST(WeightSet, ABoxOutsideTheVolumeOrInvertedIsRefused) {
    for (const PositionBox& bad :
         {PositionBox{{0.6f, 0, 0}, {0.5f, 1, 1}}, PositionBox{{0, 0, 0}, {1, 1.5f, 1}},
          PositionBox{{0, -0.1f, 0}, {1, 1, 1}}, PositionBox{{0, 0, NAN}, {1, 1, 1}}}) {
        WeightSet w = small_set();
        w.box = bad;
        EXPECT_THROW(w.validate(), std::invalid_argument);
        std::vector<std::uint8_t> out;
        EXPECT_THROW(encode_weight_set(w, out), std::invalid_argument);
        nlohmann::json j = small_set();
        j["position_box"] = {{"lo", bad.lo}, {"hi", bad.hi}};
        if (!std::isnan(bad.lo[2])) {  // JSON has no NaN: that case is the binary reader's
            EXPECT_THROW(j.get<WeightSet>(), std::invalid_argument);
        }
    }
    nlohmann::json older = small_set();
    older.erase("position_box");  // a volpaint-weights/1 file of an older trainer
    EXPECT_EQ(older.get<WeightSet>().box, PositionBox{});
}

TEST(WeightSet, RecordsDecodeBackToBackAndJsonRoundTrips) {
    WeightSet second = small_set();
    second.material_id = 9;
    second.b2 = -1e-30f;
    std::vector<std::uint8_t> bytes = record(small_set());
    encode_weight_set(second, bytes);
    std::span<const std::uint8_t> in(bytes);
    EXPECT_EQ(decode_weight_set(in), small_set());
    EXPECT_EQ(decode_weight_set(in), second);
    EXPECT_TRUE(in.empty());
    EXPECT_EQ(nlohmann::json(second).get<WeightSet>(), second);
}

// Each fault, refused by validate, by the encoder (so nothing refused is ever written), by the
// JSON reader and by the binary reader, all with the same check.
TEST(WeightSet, OneValidatorRefusesTheSameFaultsInEveryEncoding) {
    const std::vector<std::pair<std::string, std::function<void(WeightSet&)>>> faults = {
        {"no inputs",
         [](WeightSet& w) {
             w.inputs = 0;
             w.w1.clear();
         }},
        {"too many hidden units",
         [](WeightSet& w) {
             w.hidden = kMaxWeightSetHidden + 1;
             w.w1.assign(std::size_t(w.inputs) * w.hidden, 0.5f);
             w.b1.assign(w.hidden, 0.5f);
             w.w2.assign(w.hidden, 0.5f);
         }},
        {"arrays too short", [](WeightSet& w) { w.w1.pop_back(); }},
        {"NaN", [](WeightSet& w) { w.w2[0] = std::nanf(""); }},
        {"infinity", [](WeightSet& w) { w.b2 = INFINITY; }},
    };
    for (const auto& [what, spoil] : faults) {
        WeightSet bad = small_set();
        spoil(bad);
        EXPECT_THROW(bad.validate(), std::invalid_argument) << what;
        std::vector<std::uint8_t> out;
        EXPECT_THROW(encode_weight_set(bad, out), std::invalid_argument) << what;
        EXPECT_THROW(nlohmann::json(bad).get<WeightSet>(), std::invalid_argument) << what;
    }
    // The binary reader sees the same faults in bytes: a NaN, and shapes out of bounds.
    auto nan = record(small_set());
    const float q = std::nanf("");
    std::memcpy(nan.data() + nan.size() - 4, &q, 4);
    EXPECT_THROW(decoded(nan), std::invalid_argument);
    auto zero = record(small_set());
    zero[12] = zero[13] = 0;  // inputs
    EXPECT_THROW(decoded(zero), std::invalid_argument);
    auto huge = record(small_set());
    huge[14] = 0x01;  // hidden 1025
    huge[15] = 0x04;
    EXPECT_THROW(decoded(huge), std::invalid_argument);
}

TEST(WeightSet, ACutRecordIsRefusedBeforeAllocating) {
    auto bytes = record(small_set());
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(n));
        EXPECT_THROW(decoded(cut), std::invalid_argument) << n << " bytes";
    }
    // Inputs 1024, hidden 1024: 4 MiB claimed, 20 bytes held.
    bytes[12] = 0x00;
    bytes[13] = 0x04;
    bytes[14] = 0x00;
    bytes[15] = 0x04;
    try {
        decoded(bytes);
        FAIL() << "a record claiming 4 MiB of weights was read";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("claims more weights"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace volpaint
