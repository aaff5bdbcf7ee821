// Every feature-spec combination generates a shader that compiles and links on llvmpipe and
// contains nothing for the features it leaves out.
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "renderer/gl_handle.h"
#include "renderer/osmesa_context.h"
#include "renderer/shader_generator.h"

namespace volpaint {
namespace {

std::vector<FeatureSpec> every_valid_spec() {
    std::vector<FeatureSpec> specs;
    for (int channels : {1, 3})
        for (bool value : {false, true})
            for (bool gradient : {false, true})
                for (int neighbours : {0, 6, 12})
                    for (bool position : {false, true})
                        for (bool squared : {false, true}) {
                            FeatureSpec s{channels, value, gradient, neighbours, position, squared};
                            // Encodings on half the specs, with and without the other positions;
                            // the count stays that of the specs valid without them.
                            if (value != gradient) s.position_frequencies = 2;
                            try {
                                s.validate();
                                specs.push_back(s);
                            } catch (const std::invalid_argument&) {
                            }
                        }
    return specs;
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

void expect_only_enabled_features(const std::string& src, const FeatureSpec& spec, int hidden,
                                  bool shading) {
    EXPECT_EQ(count(src, "    float f"), spec.input_count());
    const bool scalar_gradient = spec.gradient && spec.channels == 1;
    EXPECT_EQ(src.find("// grad\n") != std::string::npos, scalar_gradient);
    EXPECT_EQ(src.find("n+x1") != std::string::npos, spec.neighbours >= 6);
    EXPECT_EQ(src.find("n+x2") != std::string::npos, spec.neighbours == 12);
    const bool encoded = spec.position_frequencies > 0;
    EXPECT_EQ(src.find("uPosScale") != std::string::npos,
              spec.position || spec.position_squared || encoded);
    EXPECT_EQ(src.find("// pos_x\n") != std::string::npos, spec.position);
    EXPECT_EQ(src.find("// pos_x2\n") != std::string::npos, spec.position_squared);
    EXPECT_EQ(src.find("// pos_z_cos1\n") != std::string::npos, encoded);
    // One vec3 sine and cosine for all axes, at the lowest octave; the others double its angle.
    EXPECT_EQ(count(src, "sin("), encoded ? 1 : 0);
    EXPECT_EQ(count(src, "cos("), encoded ? 1 : 0);
    const std::string top = std::to_string(spec.position_frequencies - 1);
    EXPECT_EQ(src.find("vec3 s" + top + " = ") != std::string::npos, encoded);
    EXPECT_EQ(src.find("uColour") != std::string::npos, spec.channels == 3);
    if (spec.channels == 1) {
        // Packed tap textures: only as many as the taps used need.
        const bool central = scalar_gradient || spec.neighbours >= 6;
        EXPECT_EQ(src.find("uTaps1") != std::string::npos, central);
        EXPECT_EQ(src.find("uTaps2") != std::string::npos, spec.neighbours == 12);
        EXPECT_EQ(src.find("uTaps0") != std::string::npos, spec.value || central || shading);
    } else {
        EXPECT_EQ(count(src, "texture(uColour"), (spec.value ? 1 : 0) + spec.neighbours);
    }
    // The exact hidden count: full vec4 groups, then one group as wide as what is left.
    const int groups = hidden_groups(hidden);
    EXPECT_NE(src.find("a" + std::to_string(groups - 1) + " = uB1"), std::string::npos);
    EXPECT_EQ(src.find("a" + std::to_string(groups) + " = uB1"), std::string::npos);
    const int last = hidden - 4 * (groups - 1);
    const std::string last_type = last == 1 ? "float" : "vec" + std::to_string(last);
    EXPECT_NE(src.find(last_type + " a" + std::to_string(groups - 1) + " = "), std::string::npos);
    EXPECT_EQ(count(src, " += f"), spec.input_count() * groups);
}

TEST(RenderShader, EveryFeatureSpecCompilesLinksAndHasNoDisabledFeature) {
    OsMesaContext context(4, 4);
    const auto specs = every_valid_spec();
    EXPECT_EQ(specs.size(), 70u);  // 47 scalar + 23 colour
    int n = 0;
    for (const FeatureSpec& spec : specs) {
        const int hidden = 1 + n % 7;  // 1..7: every width of the last group
        const bool shading = n % 2 == 0;
        ++n;
        const ShaderLayout layout{.spec = spec, .live_hidden = hidden, .shading = shading};
        SCOPED_TRACE(testing::Message()
                     << "channels " << spec.channels << " value " << spec.value << " gradient "
                     << spec.gradient << " neighbours " << spec.neighbours << " position "
                     << spec.position << " encodings " << spec.position_frequencies << " hidden "
                     << hidden);
        for (ShaderMode mode : {ShaderMode::RayCast, ShaderMode::ProbabilitySlice}) {
            const std::string src = generate_fragment_shader(layout, mode);
            expect_only_enabled_features(src, spec, hidden, shading && mode == ShaderMode::RayCast);
            EXPECT_NO_THROW(make_program(context.gl(), generate_vertex_shader(), src));
        }
    }
}

TEST(RenderShader, BakedAndTransferFunctionLayoutsCompileWithoutNetwork) {
    OsMesaContext context(4, 4);
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    for (const ShaderLayout& layout :
         {ShaderLayout{.spec = spec, .baked_count = 3},
          ShaderLayout{.spec = spec, .transfer_function = true},
          ShaderLayout{.spec = spec, .live_hidden = 6, .baked_count = 2, .transfer_function = true},
          ShaderLayout{.spec = spec, .baked_count = 3, .bricked = true},
          ShaderLayout{.spec = spec,
          .live_hidden = 6,
          .baked_count = 2,
          .transfer_function = true,
          .bricked = true}}) {
        const std::string src = generate_fragment_shader(layout, ShaderMode::RayCast);
        EXPECT_EQ(src.find("uW1") != std::string::npos, layout.live_hidden > 0);
        EXPECT_EQ(count(src, "texture(uBaked"), layout.baked_count);
        // A baked-only scene fetches no volume texture at all: one fetch per frozen material.
        if (!layout.live_hidden && !layout.transfer_function) {
            EXPECT_EQ(src.find("uTaps"), std::string::npos);
        }
        EXPECT_NO_THROW(make_program(context.gl(), generate_vertex_shader(), src));
    }
}

TEST(RenderShader, BrokenSourceReportsTheCompilerLog) {
    OsMesaContext context(4, 4);
    try {
        make_program(context.gl(), generate_vertex_shader(),
                     "#version 330 core\nvoid main() { nope; }\n");
        FAIL() << "expected a compile error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("fragment shader does not compile"),
                  std::string::npos);
        EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos);
    }
}

}  // namespace
}  // namespace volpaint
