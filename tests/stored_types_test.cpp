// A volume keeps the type its file stores, and every consumer reads values through its ValueMap:
// the same values stored as uint8, int8, int16, uint16 or float32 (and a colour volume as rgb24 or
// as three float channels) give the same probabilities, samples and normalisation bit for bit, and
// the same rendered image within the shader's tolerance.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "common/classify/classify.h"
#include "common/features/feature_spec_text.h"
#include "common/features/normalisation.h"
#include "common/paint/paint_layer.h"
#include "common/volume/phantom.h"
#include "common/volume/volume_hash.h"
#include "common/volume/volume_io.h"
#include "render_fixtures.h"
#include "renderer/band_network.h"
#include "renderer/osmesa_context.h"
#include "renderer/volume_renderer.h"
#include "tests/scratch_dir.h"

namespace volpaint {
namespace {

// The values of `v` as a float32 volume: the copy every stored type must match.
Volume float_copy(const Volume& v) {
    std::vector<float> values(v.value_count());
    v.values(0, values);
    Volume out(v.dims(), v.channels(), v.spacing(), std::move(values));
    out.orientation = v.orientation;
    return out;
}

// `v`'s stored values (integers exact in T) stored as T under `map`.
template <typename T>
Volume stored_as(const Volume& v, DataType type, ValueMap map = {}) {
    Volume out(v.dims(), v.channels(), v.spacing(), type, map);
    const auto to = out.stored_as<T>();
    for (std::size_t i = 0; i < to.size(); ++i) to[i] = static_cast<T>(v.value(i));
    return out;
}

// Half the head phantom's values, 0..127: they fit every stored type, int8 included.
Volume half_head(int size) {
    const Volume head = make_head_phantom(size, 3).volume;
    Volume out(head.dims(), 1, head.spacing(), DataType::UInt8);
    const auto from = head.stored_as<std::uint8_t>();
    const auto to = out.stored_as<std::uint8_t>();
    for (std::size_t i = 0; i < to.size(); ++i) to[i] = from[i] / 2;
    return out;
}

std::vector<Volume> every_scalar_type(const Volume& base) {
    std::vector<Volume> out;
    out.push_back(stored_as<std::uint8_t>(base, DataType::UInt8));
    out.push_back(stored_as<std::int8_t>(base, DataType::Int8));
    out.push_back(stored_as<std::int16_t>(base, DataType::Int16));
    out.push_back(stored_as<std::uint16_t>(base, DataType::UInt16));
    return out;
}

bool same_bits(std::span<const float> a, std::span<const float> b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

std::vector<float> probabilities(const Volume& v, const FeatureSpec& spec, const WeightSet& w) {
    std::vector<float> p(std::size_t(v.dims().count()));
    classify_volume(v, spec, w, p);
    return p;
}

std::vector<float> slice(const Volume& v, const FeatureSpec& spec, const WeightSet& w, int axis,
                         std::int64_t index) {
    const Dims& d = v.dims();
    const std::int64_t extent[3] = {d.x, d.y, d.z};
    std::vector<float> p(std::size_t(d.count() / extent[axis]));
    classify_slice(v, spec, w, axis, index, p);
    return p;
}

PaintLayer painted(const Dims& d) {
    PaintLayer paint(d);
    paint.apply_all({{2, {10, 10, 10}, 4, Paint::Material},
                     {0, {10, 8, 12}, 3, Paint::Material},
                     {2, {1, 1, 10}, 2, Paint::Background},
                     {1, {18, 18, 0}, 3, Paint::Background}});
    return paint;
}

void expect_same_results(const Volume& stored, const Volume& reference, const FeatureSpec& spec,
                         const std::string& what) {
    const WeightSet w = test::random_weights(spec, 8, 17);
    EXPECT_TRUE(same_bits(probabilities(stored, spec, w), probabilities(reference, spec, w)))
        << what;
    for (int axis = 0; axis < 3; ++axis)
        EXPECT_TRUE(same_bits(slice(stored, spec, w, axis, 5), slice(reference, spec, w, axis, 5)))
            << what << " slice along axis " << axis;
    const PaintLayer paint = painted(stored.dims());
    const SampleSet a = extract_samples(stored, spec, paint),
                    b = extract_samples(reference, spec, paint);
    EXPECT_TRUE(same_bits(a.features, b.features)) << what;
    EXPECT_EQ(a.labels, b.labels) << what;
    const Normalisation na = normalisation_from_volume(stored, spec);
    const Normalisation nb = normalisation_from_volume(reference, spec);
    EXPECT_TRUE(same_bits(na.offset, nb.offset) && same_bits(na.scale, nb.scale)) << what;
}

TEST(StoredTypes, EveryScalarTypeClassifiesAsItsFloatCopyBitForBit) {
    const Volume base = half_head(20);
    const Volume reference = float_copy(base);
    for (const char* spec_text : {"value", "recommended"}) {
        const FeatureSpec spec = parse_feature_spec(spec_text);
        for (const Volume& v : every_scalar_type(base))
            expect_same_results(v, reference, spec,
                                to_string(v.stored_type()) + " with " + spec_text);
    }
}

TEST(StoredTypes, ScaledIntegersClassifyAsTheirFloatValuesBitForBit) {
    // NIfTI's scl_slope / scl_inter: the float copy holds stored * slope + inter, rounded once.
    const Volume base = half_head(20);
    const ValueMap map{0.37f, -12.5f};
    const Volume scaled = stored_as<std::int16_t>(base, DataType::Int16, map);
    const Volume reference = float_copy(scaled);
    EXPECT_EQ(reference.at(3, 4, 5), map.value(std::int16_t(base.at(3, 4, 5))));
    EXPECT_EQ(scaled.value_range(), reference.value_range());
    expect_same_results(scaled, reference, parse_feature_spec("recommended"), "scaled int16");
}

TEST(StoredTypes, Rgb24ClassifiesAsThreeFloatChannelsBitForBit) {
    const Volume rgb = make_rgb_phantom(20, 5).volume;
    ASSERT_EQ(rgb.stored_type(), DataType::RGB24);
    EXPECT_EQ(rgb.memory_bytes(), std::size_t(rgb.dims().count()) * 3);
    const Volume reference = float_copy(rgb);
    expect_same_results(rgb, reference, FeatureSpec::paper_rgb(6), "rgb24");
    EXPECT_EQ(volume_hash(rgb), volume_hash(reference));
}

// A MetaImage of `v`'s values as `element` (MET_UCHAR...), T the C++ type of one.
template <typename T>
void write_metaimage(const std::string& path, const Volume& v, const char* element) {
    std::ofstream out(path, std::ios::binary);
    out << "ObjectType = Image\nNDims = 3\nDimSize = " << v.dims().x << " " << v.dims().y << " "
        << v.dims().z << "\nElementType = " << element << "\nElementDataFile = LOCAL\n";
    for (std::size_t i = 0; i < v.value_count(); ++i) {
        const T value = static_cast<T>(v.value(i));
        out.write(reinterpret_cast<const char*>(&value), sizeof value);
    }
}

TEST(StoredTypes, FilesKeepTheirStoredTypeOneValueAtItsOwnSize) {
    const auto dir = testing::scratch_dir();
    const Volume base = half_head(16);
    const std::size_t voxels = std::size_t(base.dims().count());
    struct Case {
        DataType type;
        std::size_t bytes;
    };
    for (const Case c :
         {Case{DataType::UInt8, 1}, Case{DataType::Int8, 1}, Case{DataType::Int16, 2},
          Case{DataType::UInt16, 2}, Case{DataType::Float32, 4}, Case{DataType::Int32, 4},
          Case{DataType::Float64, 4}}) {
        const std::string type = to_string(c.type);
        for (const char* ext : {".nii", ".nii.gz"}) {
            const auto path = (dir / ("v_" + type + ext)).string();
            write_nifti(path, base, {.datatype = c.type});
            const Volume loaded = load_volume(path);
            EXPECT_EQ(loaded.stored_type(), kept_type(c.type)) << path;
            EXPECT_EQ(loaded.memory_bytes(), voxels * c.bytes) << path;
            EXPECT_EQ(volume_hash(loaded), volume_hash(base)) << path;
        }
        for (const bool big_endian : {false, true}) {
            const auto path =
                (dir / ("v_" + type + (big_endian ? "_be" : "_le") + ".raw")).string();
            write_raw_with_sidecar(path, base, c.type, big_endian);
            const Volume loaded = load_volume(path);
            EXPECT_EQ(loaded.stored_type(), kept_type(c.type)) << path;
            EXPECT_EQ(loaded.memory_bytes(), voxels * c.bytes) << path;
            EXPECT_EQ(volume_hash(loaded), volume_hash(base)) << path;
        }
    }
    // Through the ITK adapter: MetaImage's LPS grid turns to RAS, so compare the values' range.
    write_metaimage<std::uint8_t>((dir / "u8.mha").string(), base, "MET_UCHAR");
    write_metaimage<std::int8_t>((dir / "i8.mha").string(), base, "MET_CHAR");
    write_metaimage<std::int16_t>((dir / "i16.mha").string(), base, "MET_SHORT");
    write_metaimage<std::uint16_t>((dir / "u16.mha").string(), base, "MET_USHORT");
    for (const auto& [name, type] :
         {std::pair{"u8.mha", DataType::UInt8}, std::pair{"i8.mha", DataType::Int8},
          std::pair{"i16.mha", DataType::Int16}, std::pair{"u16.mha", DataType::UInt16}}) {
        const Volume loaded = load_volume((dir / name).string());
        EXPECT_EQ(loaded.stored_type(), type) << name;
        EXPECT_EQ(loaded.memory_bytes(), voxels * loaded.value_bytes()) << name;
        EXPECT_EQ(loaded.value_range(), base.value_range()) << name;
    }
}

TEST(StoredTypes, AColin27LikeUint8FileHoldsOneBytePerVoxel) {
    const auto dir = testing::scratch_dir();
    const Volume head = make_head_phantom(48, 3).volume;
    const auto path = (dir / "colin_like.nii.gz").string();
    write_nifti(path, head, {.datatype = DataType::UInt8});
    const Volume loaded = load_volume(path);
    EXPECT_EQ(loaded.stored_type(), DataType::UInt8);
    EXPECT_EQ(loaded.memory_bytes(), std::size_t(head.dims().count()));
    EXPECT_EQ(loaded.value_range(), head.value_range());
}

TEST(StoredTypes, FloatAccessToAnIntegerVolumeIsRefused) {
    const Volume v(Dims{2, 2, 2}, 1, {}, DataType::UInt16);
    EXPECT_THROW(v.floats(), std::logic_error);
    EXPECT_THROW(Volume(Dims{2, 2, 2}, 1, {}, DataType::Float64), std::invalid_argument);
}

int worst_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    int worst = a.size() == b.size() ? 0 : 255;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
    return worst;
}

struct Rendering {
    OsMesaContext context{64, 64};
    VolumeRenderer renderer{context};
    std::vector<std::uint8_t> operator()(const Volume& v, const FeatureSpec& spec,
                                         const WeightSet& weights) {
        renderer.set_scene(test::live_scene(std::make_shared<Volume>(v), spec, weights.hidden));
        renderer.update_weights(weights);
        renderer.render({.azimuth_deg = 60, .elevation_deg = 25, .distance = 2.2f},
                        RenderSettings{});
        return renderer.read_rgb();
    }
};

// The tolerance of the GL path against the CPU reference (render_image_test): 3 steps of 255.
constexpr int kImageTolerance = 3;
// RGBA8 taps hold the stored bytes exactly, but llvmpipe filters unorm8 texels with 8-bit
// weights: between voxel centres the image moves further (measured: 12 steps at worst).
constexpr int kEightBitTapTolerance = 24;

TEST(StoredTypes, EveryStoredTypeRendersAsItsFloatCopy) {
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    const WeightSet weights = make_band_network(spec, 35, 67, 6);
    const Volume base = half_head(32);
    for (const bool eight_bit : {false, true}) {
        Rendering render;
        render.renderer.set_eight_bit_taps(eight_bit);
        const auto reference = render(float_copy(base), spec, weights);
        EXPECT_EQ(render.renderer.tap_format(), TexelFormat::Rgba16);
        EXPECT_GT(test::mean_brightness(reference), 5.0);
        for (const Volume& v : every_scalar_type(base)) {
            const std::string what = to_string(v.stored_type()) + (eight_bit ? ", rgba8" : "");
            const bool byte = v.value_bytes() == 1;
            EXPECT_LE(worst_difference(render(v, spec, weights), reference),
                      eight_bit && byte ? kEightBitTapTolerance : kImageTolerance)
                << what;
            EXPECT_EQ(render.renderer.tap_format(),
                      eight_bit && byte ? TexelFormat::Rgba8 : TexelFormat::Rgba16)
                << what;
        }
    }
}

TEST(StoredTypes, Rgb24RendersAsThreeFloatChannels) {
    const FeatureSpec spec = FeatureSpec::paper_rgb(6);
    const Volume rgb = make_rgb_phantom(24, 5).volume;
    const WeightSet weights = test::random_weights(spec, 6, 9);
    for (const bool eight_bit : {false, true}) {
        Rendering render;
        render.renderer.set_eight_bit_taps(eight_bit);
        const auto reference = render(float_copy(rgb), spec, weights);
        EXPECT_LE(worst_difference(render(rgb, spec, weights), reference),
                  eight_bit ? kEightBitTapTolerance : kImageTolerance)
            << (eight_bit ? "rgba8" : "rgba16");
    }
}

}  // namespace
}  // namespace volpaint
