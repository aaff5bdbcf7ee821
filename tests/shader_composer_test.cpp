// The composer fills the //VP:: slots of the embedded .glsl templates and refuses, with the file
// and the slot, anything left unfilled or unknown; every generated shader states the one GLSL
// version; every uniform a generated shader declares is one the renderer looks up.
#include <regex>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "embedded_shaders.h"
#include "renderer/components/shader_components.h"
#include "renderer/gl_version.h"
#include "renderer/occupancy.h"
#include "renderer/shader_composer.h"
#include "renderer/shader_generator.h"
#include "renderer/text_overlay.h"

namespace volpaint {
namespace {

// The message of the std::logic_error that composing throws ("" when it does not throw).
std::string compose_error(std::string_view text, const ShaderSlots& slots) {
    try {
        compose_shader({"test.glsl", text}, slots);
    } catch (const std::logic_error& e) {
        return e.what();
    }
    return "";
}

bool has(const std::string& text, const std::string& what) {
    return text.find(what) != std::string::npos;
}

TEST(ShaderComposer, FillsSlotsRemovesEmptyOnesAndStatesTheVersion) {
    const std::string out =
        compose_shader({"test.glsl", "//VP::Version\nint a;\n    //VP::Body\n//VP::Gone\nint c;\n"},
                       {{"Body", "    int b;"}, {"Gone", ""}});
    EXPECT_EQ(out, glsl_version_line() + "\nint a;\n    int b;\nint c;\n");
    EXPECT_EQ(glsl_version_line(), "#version " + std::to_string(kGlslVersion) + " core");
}

TEST(ShaderComposer, SlotWithoutCodeNamesFileSlotAndLine) {
    const std::string e = compose_error("//VP::Version\nint a;\n//VP::Body\n", {});
    EXPECT_TRUE(has(e, "test.glsl")) << e;
    EXPECT_TRUE(has(e, "//VP::Body")) << e;
    EXPECT_TRUE(has(e, "line 3")) << e;
}

TEST(ShaderComposer, CodeForASlotTheTemplateLacksIsRefused) {
    const std::string e =
        compose_error("//VP::Version\n//VP::Body\n", {{"Body", ""}, {"Tail", ""}});
    EXPECT_TRUE(has(e, "no slot //VP::Tail")) << e;
}

TEST(ShaderComposer, MarkerLeftInTheResultIsRefused) {
    const std::string e =
        compose_error("//VP::Version\n//VP::Body\n", {{"Body", "int a;\n//VP::Inner\n"}});
    EXPECT_TRUE(has(e, "left unreplaced")) << e;
    EXPECT_TRUE(has(e, "//VP::Inner")) << e;
}

TEST(ShaderComposer, MalformedDuplicateAndMisplacedMarkersAreRefused) {
    EXPECT_TRUE(has(compose_error("//VP::Version\nint a; //VP::Body\n", {{"Body", ""}}),
                    "does not stand alone"));
    EXPECT_TRUE(
        has(compose_error("//VP::Version\n//VP::Body;\n", {{"Body", ""}}), "does not stand alone"));
    EXPECT_TRUE(has(compose_error("//VP::Version\n//VP::A\n//VP::A\n", {{"A", ""}}),
                    "appears twice (lines 2 and 3)"));
    EXPECT_TRUE(has(compose_error("int a;\n//VP::Version\n", {}), "line 1 must be //VP::Version"));
    EXPECT_TRUE(has(compose_error("", {}), "empty"));
    EXPECT_TRUE(has(compose_error("//VP::Version\n", {{"Version", "#version 450 core"}}),
                    "filled by the composer"));
}

std::vector<ShaderLayout> sample_layouts() {
    std::vector<ShaderLayout> layouts;
    for (const FeatureSpec& spec :
         {FeatureSpec::paper_scalar(), FeatureSpec::recommended_scalar(), FeatureSpec::paper_rgb(6),
          FeatureSpec::paper_rgb(12), FeatureSpec{1, true, true, 12, true, true}})
        for (int hidden : {0, 3, 8})
            for (int baked : {0, kMaxBaked})
                for (bool tf : {false, true})
                    for (bool shading : {false, true})
                        layouts.push_back({.spec = spec,
                                           .live_hidden = hidden,
                                           .baked_count = baked,
                                           .transfer_function = tf,
                                           .shading = shading});
    // Bricked scenes (scalar only) read the same textures through the page table.
    const std::size_t whole = layouts.size();
    for (std::size_t i = 0; i < whole; ++i)
        if (layouts[i].spec.channels == 1) {
            layouts.push_back(layouts[i]);
            layouts.back().bricked = true;
        }
    return layouts;
}

// Every shader the generator makes, for the sample layouts and both modes.
std::vector<std::string> generated_sources() {
    std::vector<std::string> sources{generate_vertex_shader()};
    for (const ShaderLayout& l : sample_layouts()) {
        sources.push_back(generate_fragment_shader(l, ShaderMode::RayCast));
        if (l.live_hidden > 0)
            sources.push_back(generate_fragment_shader(l, ShaderMode::ProbabilitySlice));
    }
    return sources;
}

TEST(ShaderComposer, EveryGeneratedShaderStatesTheOneVersionAndHasNoMarkerLeft) {
    for (const std::string& src : generated_sources()) {
        EXPECT_EQ(src.substr(0, src.find('\n')), glsl_version_line());
        EXPECT_EQ(src.find("#version", 1), std::string::npos);
        EXPECT_FALSE(has(src, "VP::Version"));
        EXPECT_FALSE(has(src, "//VP::"));
    }
}

TEST(ShaderComposer, OccupancyArraySizeComesFromTheCppConstant) {
    const std::string src = generate_fragment_shader(
        {.spec = FeatureSpec::paper_scalar(), .live_hidden = 4}, ShaderMode::RayCast);
    EXPECT_TRUE(has(src, "const int kOccupancyWords = " + std::to_string(kOccupancyWords) + ";"));
    EXPECT_TRUE(has(src, "uniform uint uOccupancy[kOccupancyWords];"));
    EXPECT_FALSE(has(std::string(shaders::kRaycastFrag.text), std::to_string(kOccupancyWords)));
}

std::set<std::string> declared_uniforms(const std::string& src) {
    static const std::regex declaration(R"(\buniform\s+\w+\s+(\w+))");
    std::set<std::string> names;
    for (std::sregex_iterator it(src.begin(), src.end(), declaration), end; it != end; ++it)
        names.insert((*it)[1]);
    return names;
}

std::set<std::string> names_the_renderer_looks_up() {
    std::set<std::string> names;
    ShaderComponents().locate([&](const std::string& name) {
        EXPECT_TRUE(names.insert(name).second) << name << " looked up twice";
        return -1;
    });
    return names;
}

TEST(ShaderUniforms, EveryDeclaredUniformIsLookedUpAndEveryLookedUpOneIsDeclared) {
    const std::set<std::string> looked_up = names_the_renderer_looks_up();
    std::set<std::string> declared;
    for (const std::string& src : generated_sources()) declared.merge(declared_uniforms(src));
    std::set<std::string> never_set, never_declared;
    for (const std::string& name : declared)
        if (!looked_up.contains(name)) never_set.insert(name);
    for (const std::string& name : looked_up)
        if (!declared.contains(name)) never_declared.insert(name);
    EXPECT_EQ(never_set, std::set<std::string>{}) << "declared in GLSL, never looked up";
    EXPECT_EQ(never_declared, std::set<std::string>{}) << "looked up, declared by no shader";
}

TEST(ShaderUniforms, OverlayTemplatesDeclareTheOverlayNames) {
    std::set<std::string> declared = declared_uniforms(std::string(shaders::kOverlayVert.text));
    declared.merge(declared_uniforms(std::string(shaders::kOverlayFrag.text)));
    EXPECT_EQ(declared,
              (std::set<std::string>{TextOverlay::kViewportUniform, TextOverlay::kColourUniform}));
}

}  // namespace
}  // namespace volpaint
