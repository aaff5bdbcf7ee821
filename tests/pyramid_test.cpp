// The 2x2x2-mean pyramid: its levels' dims, odd edges, rounding, several channels.
#include <cstring>

#include <gtest/gtest.h>

#include "common/volume/pyramid.h"

namespace volpaint {
namespace {

template <typename T>
std::vector<std::byte> bytes_of(const std::vector<T>& values) {
    std::vector<std::byte> out(values.size() * sizeof(T));
    std::memcpy(out.data(), values.data(), out.size());
    return out;
}

template <typename T>
std::vector<T> values_of(const std::vector<std::byte>& bytes) {
    std::vector<T> out(bytes.size() / sizeof(T));
    std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
}

TEST(Pyramid, HalvesRoundingUpUntilEveryDimIsAtMost64) {
    const auto levels = pyramid_dims({512, 512, 512});
    ASSERT_EQ(levels.size(), 4u);
    EXPECT_EQ(levels.back(), (Dims{64, 64, 64}));
    const auto odd = pyramid_dims({181, 217, 3});
    ASSERT_EQ(odd.size(), 3u);
    EXPECT_EQ(odd[1], (Dims{91, 109, 2}));
    EXPECT_EQ(odd[2], (Dims{46, 55, 1}));
    EXPECT_EQ(pyramid_dims({40, 40, 40}).size(), 1u);
    EXPECT_EQ(pyramid_dims({40, 40, 40}, 3).back(), (Dims{10, 10, 10}));
    EXPECT_EQ(pyramid_dims({2, 1, 1}, 9).size(), 2u) << "stops at one voxel";
}

TEST(Pyramid, AnOddEdgeAveragesTheVoxelsPresent) {
    // 3 x 1 x 1: the second coarse voxel is the third fine one alone.
    const std::vector<std::uint16_t> fine{10, 20, 7};
    std::vector<std::byte> out(4);
    downsample(bytes_of(fine), {{0, 0, 0}, {2, 1, 1}}, {3, 1, 1}, DataType::UInt16, 1, out);
    EXPECT_EQ(values_of<std::uint16_t>(out), (std::vector<std::uint16_t>{15, 7}));
}

TEST(Pyramid, IntegerMeansRoundHalfUpAndFloatMeansAreExact) {
    const std::vector<std::int16_t> fine{-1, -2, 1, 2, -3, -3, -3, -4};  // 2x2x2
    std::vector<std::byte> out(2);
    downsample(bytes_of(fine), {{0, 0, 0}, {1, 1, 1}}, {2, 2, 2}, DataType::Int16, 1, out);
    EXPECT_EQ(values_of<std::int16_t>(out)[0], -2);  // -13 / 8 = -1.625
    const std::vector<std::int16_t> half{-1, -2};
    downsample(bytes_of(half), {{0, 0, 0}, {1, 1, 1}}, {2, 1, 1}, DataType::Int16, 1, out);
    EXPECT_EQ(values_of<std::int16_t>(out)[0], -1);  // -1.5 rounds up
    const std::vector<float> floats{0.5f, 0.25f};
    std::vector<std::byte> f(4);
    downsample(bytes_of(floats), {{0, 0, 0}, {1, 1, 1}}, {2, 1, 1}, DataType::Float32, 1, f);
    EXPECT_EQ(values_of<float>(f)[0], 0.375f);
}

TEST(Pyramid, ChannelsAreAveragedApartAndABoxAnywhereMatchesTheWholeLevel) {
    // 5 x 3 x 2 RGB, a coarse box away from the origin.
    std::vector<std::uint8_t> fine(5 * 3 * 2 * 3);
    for (std::size_t i = 0; i < fine.size(); ++i) fine[i] = static_cast<std::uint8_t>(i * 37 % 251);
    const Dims dims{5, 3, 2};
    std::vector<std::byte> all(3 * 2 * 1 * 3);
    downsample(bytes_of(fine), {{0, 0, 0}, {3, 2, 1}}, dims, DataType::RGB24, 3, all);
    // The coarse voxel (2, 1, 0) averages fine (4, 2, 0) and (4, 2, 1), per channel.
    const auto at = [&](int x, int y, int z, int c) { return fine[((z * 3 + y) * 5 + x) * 3 + c]; };
    for (int c = 0; c < 3; ++c)
        EXPECT_EQ(static_cast<int>(all[(1 * 3 + 2) * 3 + static_cast<std::size_t>(c)]),
                  (at(4, 2, 0, c) + at(4, 2, 1, c) + 1) / 2);
    const VoxelBox corner{{2, 1, 0}, {3, 2, 1}};
    const VoxelBox fine_box = finer_box(corner, dims);
    EXPECT_EQ(fine_box, (VoxelBox{{4, 2, 0}, {5, 3, 2}}));
    std::vector<std::byte> fine_part;
    for (std::int64_t z = fine_box.lo[2]; z < fine_box.hi[2]; ++z)
        for (int c = 0; c < 3; ++c)
            fine_part.push_back(static_cast<std::byte>(at(4, 2, static_cast<int>(z), c)));
    std::vector<std::byte> one(3);
    downsample(fine_part, corner, dims, DataType::RGB24, 3, one);
    EXPECT_TRUE(std::equal(one.begin(), one.end(), all.begin() + (1 * 3 + 2) * 3));
}

}  // namespace
}  // namespace volpaint
