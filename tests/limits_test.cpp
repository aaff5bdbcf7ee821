// The bounds on what sessions, stroke files, the engine and the wire hold: kMaxMaterials
// materials, kMaxStrokes strokes, kMaxPaintedVoxels samples, JSON within its size and nesting.
// Each refusal names the file (or message) and the limit, and changes nothing.
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/base/json_limits.h"
#include "common/paint/paint_limits.h"
#include "common/session/session.h"
#include "common/volume/phantom.h"
#include "protocol/messages.h"
#include "tests/protocol_test_support.h"
#include "tests/scratch_dir.h"
#include "tests/session_file_bytes.h"
#include "tests/session_load_error.h"
#include "trainer/batch/stroke_script.h"
#include "trainer/engine/engine.h"

namespace volpaint {
namespace {

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::string write_file(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// "m3": appended, not "m" + a string (GCC 12 warns of an overlap that cannot happen there).
std::string numbered_name(std::size_t i) {
    std::string name = "m";
    name += std::to_string(i);
    return name;
}

Session session_of_materials(std::size_t count) {
    Session s;
    s.dims = {16, 16, 16};
    s.spec = FeatureSpec::paper_scalar();
    for (std::size_t i = 0; i < count; ++i) {
        SessionMaterial m;
        m.id = std::uint32_t(i);
        m.style.name = numbered_name(i);
        m.frozen = i + 1 < count;
        m.strokes = {{2, {8, 8, 8}, 2, Paint::Material}};
        s.materials.push_back(m);
    }
    return s;
}

// A session the writer could save, with its document edited by hand and written with a valid
// header and CRC, so only the document's own faults are left to refuse.
std::string edited_session(const std::string& path, const std::string& document) {
    return write_file(path, testing::session_file(document, ""));
}

std::string saved_document(std::size_t materials) {
    const auto path = (testing::scratch_dir() / "saved.vps").string();
    save_session(path, session_of_materials(materials));
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::uint64_t size;
    std::memcpy(&size, bytes.data() + 8, 8);
    return bytes.substr(28, size);
}

TEST(MaterialLimit, IsWhatARendererShowsOneConstantEverywhere) {
    EXPECT_EQ(kMaxMaterials, 9u);  // 8 baked into texture units, 1 live in the shader
    EXPECT_TRUE(has(material_limit_reason(), "at most 9 materials"));
}

TEST(MaterialLimit, SessionsPastItAreNeitherSavedNorLoaded) {
    const auto dir = testing::scratch_dir();
    const auto path = (dir / "ten.vps").string();
    EXPECT_NO_THROW(save_session(path, session_of_materials(kMaxMaterials)));
    try {
        save_session(path, session_of_materials(kMaxMaterials + 1));
        ADD_FAILURE() << "a session of 10 materials was saved";
    } catch (const SessionError& e) {
        EXPECT_TRUE(has(e.what(), path) && has(e.what(), "10 materials") &&
                    has(e.what(), "at most 9"))
            << e.what();
    }
    EXPECT_EQ(load_session(path).materials.size(), kMaxMaterials);  // the previous file stays

    // 300 materials written by hand: refused by count, before any material is built.
    nlohmann::json doc = nlohmann::json::parse(saved_document(1));
    const nlohmann::json one = doc["materials"][0];
    doc["materials"] = nlohmann::json::array();
    for (int i = 0; i < 300; ++i) {
        nlohmann::json m = one;
        m["id"] = i;
        doc["materials"].push_back(m);
    }
    const auto many = edited_session((dir / "300.vps").string(), doc.dump());
    const std::string e = testing::session_load_error(many);
    EXPECT_TRUE(has(e, many) && has(e, "300 materials") && has(e, "at most 9")) << e;
}

TEST(MaterialLimit, TheEngineRefusesATenthAndSaysWhyBeforehand) {
    Engine engine(std::make_shared<const Volume>(make_head_phantom(16, 2).volume),
                  FeatureSpec::paper_scalar(), TrainingOptions{});
    for (std::size_t i = 1; i < kMaxMaterials; ++i) {
        EXPECT_EQ(engine.cannot_add_material(), "");
        MaterialStyle style;
        style.name = numbered_name(i);
        engine.add_material(style);
    }
    EXPECT_EQ(engine.materials().size(), kMaxMaterials);
    EXPECT_TRUE(has(engine.cannot_add_material(), "at most 9 materials"));
    try {
        MaterialStyle tenth;
        tenth.name = "tenth";
        engine.add_material(tenth);
        ADD_FAILURE() << "a tenth material was added";
    } catch (const std::invalid_argument& e) {
        EXPECT_TRUE(has(e.what(), "'tenth'") && has(e.what(), "at most 9")) << e.what();
    }
    EXPECT_EQ(engine.materials().size(), kMaxMaterials);
    EXPECT_FALSE(engine.live().frozen);  // the live material stays live
}

TEST(MaterialLimit, StrokeFilesStartingATenthAreRefusedNamingTheFile) {
    std::vector<StrokeScript> scripts(kMaxMaterials + 1);
    for (std::size_t i = 0; i < scripts.size(); ++i) {
        scripts[i].material = numbered_name(i);
        scripts[i].path = numbered_name(i) + ".json";
    }
    scripts.insert(scripts.begin() + 1, scripts.front());  // the same material again: no new one
    EXPECT_NO_THROW(check_material_count(std::span(scripts).first(kMaxMaterials + 1)));
    try {
        check_material_count(scripts);
        ADD_FAILURE() << "ten materials' files were accepted";
    } catch (const StrokeError& e) {
        EXPECT_TRUE(has(e.what(), "m9.json") && has(e.what(), "the 10th") &&
                    has(e.what(), "at most 9"))
            << e.what();
    }
}

TEST(MaterialLimit, TheWireNeitherSendsNorTakesMore) {
    using namespace protocol;
    Scene scene = protocol::testing::make_scene(1);
    scene.materials.clear();
    for (std::uint32_t i = 0; i <= kMaxMaterials; ++i)
        scene.materials.push_back({i, MaterialStyle{}, i < kMaxMaterials, 8});
    try {
        encode(scene);
        ADD_FAILURE() << "a SCENE of 10 materials was encoded";
    } catch (const ProtocolError& e) {
        EXPECT_TRUE(has(e.what(), "SCENE: 10 materials") && has(e.what(), "at most 9")) << e.what();
    }
    const std::string text = nlohmann::json(scene).dump();
    const Frame scene_frame{kProtocolVersion, MessageType::Scene, {text.begin(), text.end()}};
    EXPECT_THROW(decode_scene(scene_frame), ProtocolError);

    WeightsMessage weights{1, {}};
    for (std::uint32_t i = 0; i <= kMaxMaterials; ++i)
        weights.sets.push_back(protocol::testing::make_weights(i, 1));
    EXPECT_THROW(encode(weights), ProtocolError);
    std::vector<std::uint8_t> payload(12, 0);
    payload[8] = std::uint8_t(kMaxMaterials + 1);
    for (const WeightSet& w : weights.sets) encode_weight_set(w, payload);
    try {
        decode_weights(Frame{kProtocolVersion, MessageType::Weights, payload});
        ADD_FAILURE() << "WEIGHTS of 10 materials were decoded";
    } catch (const ProtocolError& e) {
        EXPECT_TRUE(has(e.what(), "WEIGHTS: 10 materials")) << e.what();
    }
    weights.sets.pop_back();
    EXPECT_EQ(decode_weights(Frame{kProtocolVersion, MessageType::Weights,
                                   [&] {
                                       const auto f = encode(weights);
                                       return std::vector<std::uint8_t>(f.begin() + 16, f.end());
                                   }()})
                  .sets.size(),
              kMaxMaterials);
}

TEST(JsonLimits, SizeAndNestingAreCountedWithoutParsing) {
    EXPECT_EQ(json_nesting_depth(std::string_view("{\"a\": [[1], \"[[[[\"]}")), 3);
    EXPECT_EQ(json_limit_violation("[[]]", 4), "");
    EXPECT_TRUE(has(json_limit_violation("[[]]", 3), "4 bytes exceeds the limit of 3"));
    EXPECT_TRUE(has(json_limit_violation(std::string(1000, '['), 1 << 20), "deeper than"));
}

TEST(JsonLimits, SessionDocumentsTooDeepOrTooLargeAreRefusedBeforeParsing) {
    const auto dir = testing::scratch_dir();
    const auto deep = edited_session((dir / "deep.vps").string(), std::string(100000, '['));
    std::string e = testing::session_load_error(deep);
    EXPECT_TRUE(has(e, deep) && has(e, "deeper than the limit of 32")) << e;
    const auto large =
        edited_session((dir / "large.vps").string(), "[" + std::string(16u << 20, ' ') + "]");
    e = testing::session_load_error(large);
    EXPECT_TRUE(has(e, large) && has(e, "exceeds the limit of 16777216")) << e;
}

TEST(StrokeLimit, StrokeFilesTooDeepTooLargeOrOfTooManyStrokesAreRefusedNamingTheFile) {
    const auto dir = testing::scratch_dir();
    const auto refusal = [](const std::string& path) {
        try {
            read_strokes(path);
        } catch (const StrokeError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const auto deep = write_file((dir / "deep.json").string(), std::string(100000, '['));
    std::string e = refusal(deep);
    EXPECT_TRUE(has(e, deep) && has(e, "deeper than the limit of 32")) << e;
    const auto large =
        write_file((dir / "large.json").string(), std::string(kMaxStrokeFileBytes + 1, ' '));
    e = refusal(large);
    EXPECT_TRUE(has(e, large) && has(e, "larger than the limit of 16777216 bytes")) << e;
    std::string many = R"({"format": "volpaint-strokes/1", "strokes": [)";
    for (std::size_t i = 0; i <= kMaxStrokes; ++i)
        many += std::string(i ? "," : "") +
                R"({"axis":2,"center":[1,1,1],"radius":1,"paint":"material"})";
    many += "]}";
    ASSERT_LT(many.size(), kMaxStrokeFileBytes);
    const auto too_many = write_file((dir / "many.json").string(), many);
    e = refusal(too_many);
    EXPECT_TRUE(has(e, too_many) && has(e, "131073 strokes, more than the 131072")) << e;
}

TEST(StrokeLimit, TheEngineAndSessionsHoldAtMostKMaxStrokes) {
    Engine engine(std::make_shared<const Volume>(make_head_phantom(16, 2).volume),
                  FeatureSpec::paper_scalar(), TrainingOptions{});
    const std::vector<Stroke> dabs(kMaxStrokes, Stroke{2, {8, 8, 8}, 1, Paint::Material});
    engine.paint(dabs, false);
    try {
        engine.paint(Stroke{2, {8, 8, 8}, 1, Paint::Background});
        ADD_FAILURE() << "a stroke past the limit was painted";
    } catch (const std::invalid_argument& e) {
        EXPECT_TRUE(has(e.what(), "holds 131072 strokes")) << e.what();
    }
    EXPECT_EQ(engine.live().strokes().size(), kMaxStrokes);

    Session s = session_of_materials(2);
    s.materials[1].strokes = dabs;  // with material 0's stroke, one too many
    const auto path = (testing::scratch_dir() / "many.vps").string();
    try {
        save_session(path, s);
        ADD_FAILURE() << "a session past the stroke limit was saved";
    } catch (const SessionError& e) {
        EXPECT_TRUE(has(e.what(), "131073 strokes")) << e.what();
    }
}

// A volume just over kMaxPaintedVoxels voxels (8.5 M), painted whole slice by slice in one
// action: refused before a voxel is painted or sampled.
TEST(PaintedVoxelLimit, AStrokeThatWouldPassItIsRefusedBeforePainting) {
    const Dims dims{256, 256, 130};
    ASSERT_GT(dims.count(), kMaxPaintedVoxels);
    Volume ramp(dims, 1);
    for (std::size_t i = 0; i < ramp.floats().size(); ++i) ramp.floats()[i] = float(i % 256);
    Engine engine(std::make_shared<const Volume>(std::move(ramp)), FeatureSpec::paper_scalar(),
                  TrainingOptions{});
    std::vector<Stroke> slices;
    for (std::int64_t z = 0; z < dims.z; ++z)
        slices.push_back({2, {128, 128, z}, 256, Paint::Material});
    try {
        engine.paint(slices, false);
        ADD_FAILURE() << "8.5 M painted voxels were accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_TRUE(has(e.what(), "8519680 painted voxels, more than the 8388608")) << e.what();
    }
    EXPECT_EQ(engine.live().paint.count(Paint::Material), 0);
    EXPECT_TRUE(engine.live().strokes().empty());

    Session s = session_of_materials(1);
    s.dims = dims;
    s.materials[0].strokes = slices;
    try {
        Engine::restore(engine.voxels(), s);
        ADD_FAILURE() << "a session of 8.5 M painted voxels was restored";
    } catch (const SessionError& e) {
        EXPECT_TRUE(has(e.what(), "'m0' has 8519680 painted voxels")) << e.what();
    }
}

TEST(SessionRestore, AnotherSizedVolumeIsRefusedNamingBothSizes) {
    Session s = session_of_materials(1);
    s.dims = {16, 16, 17};
    try {
        Engine::restore(std::make_shared<const Volume>(make_head_phantom(16, 2).volume), s);
        ADD_FAILURE() << "restored onto another size";
    } catch (const SessionError& e) {
        EXPECT_TRUE(has(e.what(), "16x16x17") && has(e.what(), "16x16x16")) << e.what();
    }
}

}  // namespace
}  // namespace volpaint
