// A session saved with a non-default value in every field loads back equal, field by field; older
// (volpaint-session/1) files still load; a bad document's error names the field.
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/session/session.h"
#include "tests/scratch_dir.h"
#include "tests/session_file_bytes.h"
#include "tests/session_load_error.h"

namespace volpaint {
namespace {

// Every data member of each serialised struct, through a structured binding: adding a member to
// one of these structs stops this file compiling until the binding names it, and so until
// expect_every_field_set checks that the session below gives it a non-default value (which the
// round trip then proves is saved).
auto fields(const MaterialStyle& s) {
    const auto& [name, colour, opacity, ramp] = s;
    return std::tie(name, colour, opacity, ramp);
}
auto fields(const Stroke& s) {
    const auto& [axis, center, radius, paint] = s;
    return std::tie(axis, center, radius, paint);
}
auto fields(const FeatureSpec& s) {
    const auto& [channels, value, gradient, neighbours, position, position_squared,
                 position_frequencies] = s;
    return std::tie(channels, value, gradient, neighbours, position, position_squared,
                    position_frequencies);
}
auto fields(const TrainingOptions& o) {
    const auto& [hidden, optimiser, learning_rate, momentum, batch_size, class_balance,
                 weight_decay, input_noise, position_noise, position_jitter, position_box_margin,
                 background_prior_margin, background_prior_share, average_steps, seed] = o;
    return std::tie(hidden, optimiser, learning_rate, momentum, batch_size, class_balance,
                    weight_decay, input_noise, position_noise, position_jitter, position_box_margin,
                    background_prior_margin, background_prior_share, average_steps, seed);
}
auto fields(const WeightSet& w) {
    const auto& [material_id, version, inputs, hidden, w1, b1, w2, b2, box] = w;
    return std::tie(material_id, version, inputs, hidden, w1, b1, w2, b2, box);
}
auto fields(const SessionMaterial& m) {
    const auto& [id, style, frozen, strokes, action_ends, weights] = m;
    return std::tie(id, style, frozen, strokes, action_ends, weights);
}
auto fields(const Dims& d) {
    const auto& [x, y, z] = d;
    return std::tie(x, y, z);
}
auto fields(const Session& s) {
    const auto& [volume_path, volume_hash, dims, channels, spec, training, version, materials,
                 view] = s;
    return std::tie(volume_path, volume_hash, dims, channels, spec, training, version, materials,
                    view);
}
auto fields(const SessionView& v) {
    const auto& [cursor, brush_radius, paint, tool, mode, shown_material, slicers, grey_window] = v;
    return std::tie(cursor, brush_radius, paint, tool, mode, shown_material, slicers, grey_window);
}
auto fields(const SlicerPose& p) {
    const auto& [zoom, pan_x, pan_y] = p;
    return std::tie(zoom, pan_x, pan_y);
}

template <typename T>
void expect_every_field_set(const T& value, const std::string& what) {
    const T fallback{};
    std::size_t i = 0;
    const auto differs = [&](const auto& v, const auto& d) {
        EXPECT_FALSE(v == d) << what << ": field " << i << " has its default value";
        ++i;
    };
    std::apply(
        [&](const auto&... v) {
            std::apply([&](const auto&... d) { (differs(v, d), ...); }, fields(fallback));
        },
        fields(value));
}

WeightSet non_default_weights(const FeatureSpec& spec) {
    WeightSet w;
    w.material_id = 7;
    w.version = 41;
    w.inputs = spec.input_count();
    w.hidden = 3;
    for (int i = 0; i < w.inputs * w.hidden; ++i) w.w1.push_back(0.01f * float(i) - 0.2f);
    w.b1 = {0.1f, -0.2f, 1e-7f};
    w.w2 = {1.5f, -2.5f, 3.0e5f};
    w.b2 = -0.75f;
    w.box = {{0.125f, 0.25f, 0.0f}, {0.5f, 1.0f, 0.75f}};
    return w;
}

// Not one default anywhere: every struct's every field is changed (checked by the test).
Session non_default_session() {
    Session s;
    s.volume_path = "data/colour cryosection.nii.gz";
    s.volume_hash = "xxh64:0123456789abcdef";
    s.dims = {16, 17, 18};
    s.channels = 3;
    s.spec = {.channels = 3,
              .value = false,
              .gradient = false,
              .neighbours = 12,
              .position = false,
              .position_squared = true,
              .position_frequencies = 5};
    s.training = {.hidden = 3,
                  .optimiser = OptimiserKind::SgdMomentum,
                  .learning_rate = 0.125f,
                  .momentum = 0.5f,
                  .batch_size = 37,
                  .class_balance = false,
                  .weight_decay = 0.25f,
                  .input_noise = 0.0625f,
                  .position_noise = 0.03125f,
                  .position_jitter = 0.015625f,
                  .position_box_margin = 0.0078125f,
                  .background_prior_margin = 0.1875f,
                  .background_prior_share = 0.375f,
                  .average_steps = 17,
                  .seed = 0xfeedfacecafeULL};
    s.version = 42;
    SessionMaterial frozen;
    frozen.id = 7;
    frozen.style = {"tumour", {0.25f, 0.5f, 0.75f}, 0.375f, {0.25f, 0.75f}};
    frozen.frozen = true;
    frozen.strokes = {{0, {4, 5, 6}, 3, Paint::Background},
                      {1, {1, 2, 3}, 2.5, Paint::None},
                      {2, {-1, 9, 1}, 0.5, Paint::Material}};
    frozen.action_ends = {2, 3};  // a drag of two dabs, then a click
    frozen.weights = non_default_weights(s.spec);
    SessionMaterial live;  // no weights yet: the other case of the optional
    live.id = 8;
    live.style = {"skin", {0.9f, 0.8f, 0.6f}, 0.25f, OpacityRamp::linear()};
    live.strokes = {{1, {7, 8, 9}, 4, Paint::Material}};
    live.action_ends = {1};
    s.materials = {frozen, live};
    s.view = SessionView{.cursor = {3, 4, 5},
                         .brush_radius = 6.5f,
                         .paint = "not material",
                         .tool = "eraser",
                         .mode = "uncertainty",
                         .shown_material = 1,
                         .slicers = {SlicerPose{2.5f, -10, 12.5f}, SlicerPose{0.75f, 3, 4},
                                     SlicerPose{1.5f, 0.5f, -7}},
                         .grey_window = std::array<float, 2>{-100.5f, 2000}};
    return s;
}

TEST(SessionRoundTrip, EveryFieldOfEveryStructSurvivesSaveAndLoad) {
    const Session s = non_default_session();
    expect_every_field_set(s, "Session");
    expect_every_field_set(s.dims, "Dims");
    expect_every_field_set(s.spec, "FeatureSpec");
    expect_every_field_set(s.training, "TrainingOptions");
    const SessionMaterial& m = s.materials[0];
    expect_every_field_set(m, "SessionMaterial");
    expect_every_field_set(m.style, "MaterialStyle");
    expect_every_field_set(*m.weights, "WeightSet");
    expect_every_field_set(m.strokes[0], "Stroke");  // [1] erases, [2] paints material
    expect_every_field_set(m.strokes[1], "Stroke");
    expect_every_field_set(*s.view, "SessionView");
    expect_every_field_set(s.view->slicers[0], "SlicerPose");

    const auto path = (testing::scratch_dir() / "every_field.volpaint").string();
    save_session(path, s);
    const Session back = load_session(path);
    // Field by field first, so a failure says where; then the whole, which covers new fields.
    EXPECT_EQ(back.volume_path, s.volume_path);
    EXPECT_EQ(back.volume_hash, s.volume_hash);
    EXPECT_EQ(back.dims, s.dims);
    EXPECT_EQ(back.channels, s.channels);
    EXPECT_EQ(back.spec, s.spec);
    EXPECT_TRUE(back.training == s.training);
    EXPECT_EQ(back.training.average_steps, 17);  // was reloaded as 300
    EXPECT_EQ(back.version, s.version);
    ASSERT_EQ(back.materials.size(), s.materials.size());
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const SessionMaterial& a = back.materials[i];
        const SessionMaterial& b = s.materials[i];
        EXPECT_EQ(a.id, b.id);
        EXPECT_EQ(a.style, b.style);
        EXPECT_EQ(a.frozen, b.frozen);
        EXPECT_EQ(a.strokes, b.strokes);
        EXPECT_EQ(a.action_ends, b.action_ends) << "undo groups of material " << i;
        EXPECT_EQ(a.weights, b.weights);
    }
    EXPECT_TRUE(back.view == s.view) << "the window's view";
    EXPECT_TRUE(back == s);
}

using testing::session_file;

std::string write_file(const std::string& name, const std::string& bytes) {
    const auto path = (testing::scratch_dir() / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

std::string floats_block(const std::vector<float>& v) {
    return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

// Exactly what the volpaint-session/1 writer produced (its CRC is checked below): no undo groups,
// no average_steps, weights as a shape in the JSON and floats in the block.
constexpr const char* kVersion1Document =
    R"({"features":{"channels":1,"gradient":false,"inputs":4,"neighbours":0,"position":true,)"
    R"("position_squared":false,"value":true},"format":"volpaint-session/1","materials":[{)"
    R"("colour":[0.25,0.5,0.75],"frozen":false,"id":3,"name":"brain","opacity":0.5,"strokes":[{)"
    R"("axis":2,"center":[4,5,6],"paint":"material","radius":3.0},{"axis":0,"center":[1,2,3],)"
    R"("paint":"erase","radius":2.5}],"weights":{"hidden":1,"inputs":4,"material_id":3,)"
    R"("offset":0,"version":6}}],"training":{"batch_size":128,"class_balance":true,"hidden":1,)"
    R"("input_noise":0.30000001192092896,"learning_rate":0.009999999776482582,)"
    R"("momentum":0.8999999761581421,"optimiser":"sgd","seed":9,)"
    R"("weight_decay":0.0010000000474974513},"version":7,"volume":{"channels":1,)"
    R"("dims":[16,17,18],"hash":"xxh64:0123456789abcdef","path":"head.nii.gz"}})";

TEST(SessionRoundTrip, Version1FilesLoadWithTheDefaultsOfFieldsTheyLack) {
    const std::string bytes = session_file(
        kVersion1Document, floats_block({0.5f, -1.25f, 2.0f, 0.125f, -0.75f, 3.5f, -0.5f}));
    std::uint32_t crc;
    std::memcpy(&crc, bytes.data() + 24, 4);
    ASSERT_EQ(crc, 0x839de9f4u) << "not the bytes the version 1 writer produced";
    const Session s = load_session(write_file("version1.volpaint", bytes));
    EXPECT_EQ(s.version, 7u);
    EXPECT_EQ(s.training.optimiser, OptimiserKind::SgdMomentum);
    EXPECT_EQ(s.training.seed, 9u);
    EXPECT_EQ(s.training.average_steps, TrainingOptions{}.average_steps);
    // Before the noise was split one level applied to every input, position included.
    EXPECT_EQ(s.training.position_noise, s.training.input_noise);
    EXPECT_EQ(s.training.position_jitter, 0.0f);          // no jitter before it existed
    EXPECT_LT(s.training.position_box_margin, 0.0f);      // nor a position box
    EXPECT_LT(s.training.background_prior_margin, 0.0f);  // nor a background prior
    ASSERT_EQ(s.materials.size(), 1u);
    const SessionMaterial& m = s.materials[0];
    // A file from before the ramp gets the default one.
    EXPECT_EQ(m.style, (MaterialStyle{"brain", {0.25f, 0.5f, 0.75f}, 0.5f, OpacityRamp{}}));
    EXPECT_EQ(m.strokes.size(), 2u);
    EXPECT_TRUE(m.action_ends.empty());  // Engine::restore makes each stroke its own action
    ASSERT_TRUE(m.weights.has_value());
    EXPECT_EQ(m.weights->material_id, 3u);
    EXPECT_EQ(m.weights->w1, (std::vector<float>{0.5f, -1.25f, 2.0f, 0.125f}));
    EXPECT_EQ(m.weights->b1, std::vector<float>{-0.75f});
    EXPECT_EQ(m.weights->w2, std::vector<float>{3.5f});
    EXPECT_EQ(m.weights->b2, -0.5f);
}

// The saved session's document and weight block, to rewrite one field at a time.
std::pair<nlohmann::json, std::string> saved_parts() {
    const auto path = (testing::scratch_dir() / "parts.volpaint").string();
    save_session(path, non_default_session());
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::uint64_t sizes[2];
    std::memcpy(sizes, bytes.data() + 8, 16);
    return {nlohmann::json::parse(bytes.substr(28, sizes[0])), bytes.substr(28 + sizes[0])};
}

std::string load_error(const nlohmann::json& document, const std::string& block) {
    return testing::session_load_error(
        write_file("edited.volpaint", session_file(document.dump(), block)));
}

TEST(SessionRoundTrip, BadDocumentsAreRefusedNamingTheField) {
    const auto [doc, block] = saved_parts();
    EXPECT_EQ(doc.at("format"), "volpaint-session/3");
    const auto error_when = [&, &doc = doc, &block = block](auto edit) {
        nlohmann::json d = doc;
        edit(d);
        return load_error(d, block);
    };
    const auto has = [](const std::string& what, const std::string& part) {
        return what.find(part) != std::string::npos;
    };
    std::string e = error_when([](auto& d) { d["format"] = "volpaint-session/9"; });
    EXPECT_TRUE(has(e, "'format'") && has(e, "volpaint-session/9")) << e;
    e = error_when([](auto& d) { d["training"].erase("seed"); });
    EXPECT_TRUE(has(e, "'training'") && has(e, "'seed'")) << e;
    e = error_when([](auto& d) { d["training"]["optimiser"] = "lbfgs"; });
    EXPECT_TRUE(has(e, "'optimiser'")) << e;
    e = error_when([](auto& d) { d["materials"][1].erase("opacity"); });
    EXPECT_TRUE(has(e, "materials[1]") && has(e, "'opacity'")) << e;
    e = error_when([](auto& d) { d["materials"][0]["strokes"][2]["paint"] = "glitter"; });
    EXPECT_TRUE(has(e, "stroke 2") && has(e, "'paint'")) << e;
    e = error_when([](auto& d) { d["materials"][0]["action_ends"] = {3, 2}; });
    EXPECT_TRUE(has(e, "'action_ends'")) << e;
    e = error_when([](auto& d) { d["materials"][0]["weights"]["offset"] = 1u << 20; });
    EXPECT_TRUE(has(e, "'weights'")) << e;
    e = error_when([](auto& d) { d["volume"].erase("dims"); });
    EXPECT_TRUE(has(e, "volume") && has(e, "'dims'")) << e;
    e = error_when([](auto& d) { d["view"]["mode"] = "x-ray"; });
    EXPECT_TRUE(has(e, "view") && has(e, "'mode'") && has(e, "x-ray")) << e;
    e = error_when([](auto& d) { d["view"]["slicers"][1]["zoom"] = -2; });
    EXPECT_TRUE(has(e, "view") && has(e, "slicers[1]")) << e;
    e = error_when([](auto& d) { d["view"]["slicers"].erase(2); });
    EXPECT_TRUE(has(e, "'slicers'")) << e;
}

TEST(SessionRoundTrip, SessionsWithoutAViewLoadWithNone) {
    const auto [doc, block] = saved_parts();
    nlohmann::json d = doc;
    d.erase("view");
    EXPECT_EQ(load_error(d, block), "");
    const auto path = (testing::scratch_dir() / "no_view.volpaint").string();
    Session s = non_default_session();
    s.view.reset();
    save_session(path, s);
    EXPECT_FALSE(load_session(path).view.has_value());
}

TEST(SessionRoundTrip, ASessionLoadWouldRefuseIsNotSavedAndThePreviousFileStays) {
    const auto path = (testing::scratch_dir() / "kept.volpaint").string();
    save_session(path, non_default_session());
    Session bad = non_default_session();
    bad.materials[0].weights->w2[1] = std::nanf("");
    EXPECT_THROW(save_session(path, bad), SessionError);
    bad = non_default_session();
    bad.materials[1].action_ends = {5};  // past the strokes
    EXPECT_THROW(save_session(path, bad), SessionError);
    EXPECT_TRUE(load_session(path) == non_default_session());
}

}  // namespace
}  // namespace volpaint
