#include "renderer/shader_generator.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "common/features/features.h"
#include "embedded_shaders.h"  // generated from renderer/shaders/*.glsl
#include "renderer/components/shader_components.h"
#include "renderer/occupancy.h"
#include "renderer/shader_composer.h"

namespace volpaint {

namespace {

constexpr const char* kSwizzle = "xyzw";

// Streams are used for every concatenation: GCC 12 at -O3 warns falsely (-Wrestrict) on
// `"literal" + std::string`.
template <class... Parts>
std::string cat(const Parts&... parts) {
    std::ostringstream s;
    (s << ... << parts);
    return s.str();
}

std::string vec_type(int n) {
    return n == 1 ? std::string("float") : cat("vec", n);
}

std::string swizzle(int n) {
    return n == 4 ? std::string() : cat(".", std::string(kSwizzle, n));
}

// The GLSL expression of one raw scalar tap (packed textures) or RGB tap (offset fetch).
std::string scalar_tap(int tap) {
    return cat("t", tap / kTapsPerTexture, ".", kSwizzle[tap % kTapsPerTexture]);
}

std::string rgb_tap_name(Offset o) {
    const auto part = [](int d) { return d < 0 ? cat("m", -d) : cat(d); };
    return cat("c_", part(o.dx), "_", part(o.dy), "_", part(o.dz));
}

bool reads_kind(const FeatureSpec& spec, bool (*match)(const FeatureInput&)) {
    const std::vector<FeatureInput> inputs = spec.inputs();
    return std::any_of(inputs.begin(), inputs.end(), match);
}

// Any position input (position, its square, its encodings): they need uPosScale and pn.
bool reads_position(const FeatureSpec& spec) {
    return reads_kind(spec, [](const FeatureInput& in) { return in.axis_only(); });
}

// The GLSL expression of an axis-only input (FeatureInput::axis_only): the twin of axis_input in
// common/features/features.h, over the sample's normalised position along the axis (`pn`) and
// the encodings of position_prelude.
std::string axis_input_glsl(const FeatureInput& in) {
    const std::string pos = cat("pn.", kSwizzle[in.axis]);
    switch (in.kind) {
        case InputKind::PositionSquared: {
            const std::string c = cat("(2.0 * ", pos, " - 1.0)");
            return cat(c, " * ", c);
        }
        case InputKind::PositionSine:
            return cat("s", in.octave, ".", kSwizzle[in.axis]);
        case InputKind::PositionCosine:
            return cat("c", in.octave, ".", kSwizzle[in.axis]);
        case InputKind::Position:
        case InputKind::Tap:  // not axis-only: never asked
        case InputKind::GradientMagnitude:
            break;
    }
    return pos;
}

// The normalised position and its encodings, once per sample for all three axes. Octave 0 is a
// sine and a cosine; each further octave doubles the angle of the one below (sin 2a = 2 sin a
// cos a, cos 2a = 1 - 2 sin^2 a): three multiplies instead of a transcendental. The rounding
// doubles with each octave, about 1e-5 at the highest; a GPU's own sine of a large argument is
// far worse.
std::string position_prelude(const FeatureSpec& spec) {
    if (!reads_position(spec)) return "";
    // Clamped into the weights' position box (common/features/position_box.h), which lies within
    // the voxel centres: past the paint the network sees the box's face, as the CPU does.
    std::ostringstream s;
    s << "    vec3 pn = clamp(p * uPosScale + uPosOffset, uPosLo, uPosHi);\n";
    if (spec.position_frequencies == 0) return s.str();
    // Nine significant digits: the float the CPU multiplies by (encoding_frequency).
    s.precision(9);
    s << std::showpoint << "    vec3 s0 = sin(" << encoding_frequency(0) << " * pn);\n"
      << "    vec3 c0 = cos(" << encoding_frequency(0) << " * pn);\n";
    for (int k = 1; k < spec.position_frequencies; ++k)
        s << "    vec3 s" << k << " = 2.0 * s" << k - 1 << " * c" << k - 1 << ";\n"
          << "    vec3 c" << k << " = 1.0 - 2.0 * s" << k - 1 << " * s" << k - 1 << ";\n";
    return s.str();
}

// The shader body that defines the network inputs f0, f1, ... in FeatureSpec order: the GLSL
// twin of input_value in common/features/features.h.
class FeatureWriter {
  public:
    explicit FeatureWriter(const FeatureSpec& spec) : spec_(spec) {}

    std::string write() {
        out_ << position_prelude(spec_);
        for (const FeatureInput& in : spec_.inputs())
            out_ << "    float f" << next_++ << " = " << expression(in) << ";  // "
                 << in.name(spec_.channels) << "\n";
        return out_.str();
    }

  private:
    std::string expression(const FeatureInput& in) const {
        switch (in.kind) {
            case InputKind::Tap:
                return tap(in.offset, in.channel);
            case InputKind::GradientMagnitude:
                return cat("length(vec3(", tap({1, 0, 0}, 0), " - ", tap({-1, 0, 0}, 0), ", ",
                           tap({0, 1, 0}, 0), " - ", tap({0, -1, 0}, 0), ", ", tap({0, 0, 1}, 0),
                           " - ", tap({0, 0, -1}, 0), ") * uHalfInvSpacing)");
            case InputKind::Position:
            case InputKind::PositionSquared:
            case InputKind::PositionSine:
            case InputKind::PositionCosine:
                return axis_input_glsl(in);
        }
        return "";
    }
    std::string tap(Offset o, int channel) const {
        if (spec_.channels == 1) return scalar_tap(tap_of(o));
        return cat(rgb_tap_name(o), ".", kSwizzle[channel]);
    }

    const FeatureSpec& spec_;
    std::ostringstream out_;
    int next_ = 0;
};

// The network over inputs f0..fN: hidden units in groups of four, each input one vec4
// multiply-add per group; the last group is as wide as the hidden units left.
std::string network_body(const FeatureSpec& spec, int hidden) {
    const int inputs = spec.input_count();
    const int groups = hidden_groups(hidden);
    std::ostringstream s;
    s << "    float o = uB2;\n";
    for (int g = 0; g < groups; ++g) {
        const int n = std::min(4, hidden - 4 * g);
        const std::string sw = swizzle(n), a = cat("a", g), gs = cat(g);
        s << "    " << vec_type(n) << " " << a << " = uB1[" << g << "]" << sw << ";\n";
        for (int i = 0; i < inputs; ++i)
            s << "    " << a << " += f" << i << " * uW1[" << i * groups + g << "]" << sw << ";\n";
        if (n == 1)
            s << "    o += uW2[" << gs << "].x * sig(" << a << ");\n";
        else
            s << "    o += dot(uW2[" << gs << "]" << sw << ", sig(" << a << "));\n";
    }
    s << "    float live = sig(o);\n";
    return s.str();
}

bool has_central(const ShaderLayout& l) {
    return l.spec.channels == 1 ? l.tap_needs().central : l.spec.neighbours > 0;
}

// Where the textures are read: the volume texture coordinate, or its place in the brick atlas.
std::string texture_point(const ShaderLayout& l) {
    return l.bricked ? "ap.xyz" : "p";
}

std::string atlas_prelude(const ShaderLayout& l) {
    return l.bricked ? "    vec4 ap = atlas_point(p);\n" : "";
}

// The fetch block shared by both modes: every packed texture or RGB offset that the layout
// needs, fetched once per sample and converted to raw volume units.
std::string fetch_block(const ShaderLayout& l) {
    std::ostringstream s;
    if (l.spec.channels == 1) {
        for (int t = 0; t < l.tap_needs().texture_count(); ++t)
            s << "    vec4 t" << t << " = uTapLo + uTapRange * texture(uTaps" << t << ", "
              << texture_point(l) << ");\n";
        return s.str();
    }
    if (l.live_hidden == 0) return "";
    std::vector<Offset> offsets;  // each tapped voxel once, for all its channels
    for (const FeatureInput& in : l.spec.inputs())
        if (in.kind == InputKind::Tap &&
            std::find(offsets.begin(), offsets.end(), in.offset) == offsets.end())
            offsets.push_back(in.offset);
    for (const Offset o : offsets)
        s << "    vec3 " << rgb_tap_name(o)
          << " = uTapLo.rgb + uTapRange.rgb * texture(uColour, p + uVoxel * vec3(" << o.dx << ", "
          << o.dy << ", " << o.dz << ")).rgb;\n";
    return s.str();
}

std::string live_probability_call(const ShaderLayout& l) {
    return FeatureWriter(l.spec).write() + network_body(l.spec, l.live_hidden);
}

std::string slice_shader(const ShaderLayout& l) {
    return compose_shader(
        shaders::kSliceFrag,
        {{"Declarations", ShaderComponents().slice_declarations(l)},
         {"Atlas", ShaderComponents().pages.declarations(l)},
         {"LiveProbability", cat(atlas_prelude(l), fetch_block(l), live_probability_call(l))}});
}

// The shading gradient comes from the same taps the network reads: central differences when
// the -x/-y/-z taps are fetched anyway, forward differences from texture 0 otherwise.
std::string gradient_block(const ShaderLayout& l) {
    if (!l.shading || (l.live_hidden == 0 && !l.transfer_function)) return "";
    std::ostringstream s;
    if (l.spec.channels == 1) {
        if (has_central(l))
            s << "    vec3 grad = vec3(t0.y - t1.x, t0.z - t1.y, t0.w - t1.z) * uHalfInvSpacing;\n";
        else
            s << "    vec3 grad = (t0.yzw - vec3(t0.x)) * (2.0 * uHalfInvSpacing);\n";
    } else if (l.spec.neighbours > 0 && l.live_hidden > 0) {
        const auto lum = [](Offset o) {
            return cat("dot(", rgb_tap_name(o), ", vec3(0.299, 0.587, 0.114))");
        };
        s << "    vec3 grad = vec3(" << lum({1, 0, 0}) << " - " << lum({-1, 0, 0}) << ", "
          << lum({0, 1, 0}) << " - " << lum({0, -1, 0}) << ", " << lum({0, 0, 1}) << " - "
          << lum({0, 0, -1}) << ") * uHalfInvSpacing;\n";
    } else {
        s << "    vec3 grad = vec3(0.0);\n";
    }
    return s.str();
}

// One sample's contributions, premultiplied; the materials at a point add their opacities.
std::string sample_block(const ShaderLayout& l) {
    std::ostringstream s;
    s << atlas_prelude(l) << fetch_block(l) << gradient_block(l);
    if (l.shading && (l.live_hidden > 0 || l.transfer_function))
        s << "    float lit = smoothstep(uGradientRamp.x, uGradientRamp.y, length(grad));\n";
    s << "    vec4 sum = vec4(0.0);\n";
    if (l.live_hidden > 0) {
        s << live_probability_call(l);
        s << "    float aL = ramp(live, uLiveRamp) * uLiveColour.a;\n";
        s << "    sum += aL * vec4("
          << (l.shading ? "shade(uLiveColour.rgb, grad, lit, rd)" : "uLiveColour.rgb")
          << ", 1.0);\n";
    }
    for (int b = 0; b < l.baked_count; ++b) {
        s << "    vec4 b" << b << " = texture(uBaked" << b << ", " << texture_point(l) << ");\n";
        s << "    float aB" << b << " = ramp(b" << b << ".a, uBakedRamp" << b << ") * uBakedColour"
          << b << ".a;\n";
        if (l.shading) {
            s << "    vec3 n" << b << " = b" << b << ".rgb * 2.0 - 1.0;\n";
            s << "    sum += aB" << b << " * vec4(shade(uBakedColour" << b << ".rgb, n" << b
              << ", smoothstep(0.1, 0.3, length(n" << b << ")), rd), 1.0);\n";
        } else {
            s << "    sum += aB" << b << " * vec4(uBakedColour" << b << ".rgb, 1.0);\n";
        }
    }
    if (l.transfer_function) {
        s << "    vec4 tf = texture(uTransfer, vec2((t0.x - uTransferRange.x) * uTransferRange.y, "
             "0.5));\n";
        s << "    float aT = tf.a * uTransferRange.z;\n";
        s << "    sum += aT * vec4(" << (l.shading ? "shade(tf.rgb, grad, lit, rd)" : "tf.rgb")
          << ", 1.0);\n";
    }
    // Opacities of coincident materials combine as independent absorbers; colours by weight.
    s << "    float alpha = min(sum.a, 1.0)" << (l.bricked ? " * ap.w" : "") << ";\n";
    s << "    return vec4(sum.rgb / max(sum.a, 1e-6) * alpha, alpha);\n";
    return s.str();
}

// The GLSL twin of OpacityRamp::operator() (common/paint/opacity_ramp.h).
constexpr const char* kRampFunction =
    "float ramp(float p, vec2 r) { return clamp((p - r.x) * r.y, 0.0, 1.0); }\n";

std::string ray_cast_shader(const ShaderLayout& l) {
    const ShaderComponents components;
    std::string declarations = components.ray_cast_declarations(l);
    if (l.live_hidden > 0 || l.baked_count > 0) declarations += kRampFunction;
    std::string lighting = components.march.lighting_declarations(l);
    if (l.shading) lighting += shaders::kLighting.text;
    return compose_shader(shaders::kRaycastFrag,
                          {{"Declarations", declarations},
                           {"Atlas", components.pages.declarations(l)},
                           {"Lighting", lighting},
                           {"March", components.march.declarations()},
                           {"PixelHash", std::string(shaders::kPixelHash.text)},
                           {"SampleBody", sample_block(l)}});
}

}  // namespace

int hidden_groups(int hidden) {
    return (hidden + 3) / 4;
}

int max_live_hidden(int uniform_vectors, int inputs) {
    constexpr int kFixedVectors = 64;  // camera, box, cuts, bricks, baked and material colours
    const int available = uniform_vectors - kOccupancyWords - kFixedVectors - 1;  // - uB2
    return std::max(0, 4 * (available / (inputs + 2)));  // per group: inputs x uW1, uB1, uW2
}

ShaderLayout ShaderLayout::of(const RenderScene& scene) {
    ShaderLayout l;
    l.spec = scene.spec;
    l.shading = scene.shading;
    for (const auto& m : scene.materials) {
        if (m.kind == MaterialKind::Live) l.live_hidden = m.hidden;
        if (m.kind == MaterialKind::Baked) ++l.baked_count;
        if (m.kind == MaterialKind::TransferFunction) l.transfer_function = true;
    }
    return l;
}

bool ShaderLayout::reads_position() const {
    return volpaint::reads_position(spec);
}

bool ShaderLayout::reads_gradient_magnitude() const {
    return reads_kind(
        spec, [](const FeatureInput& in) { return in.kind == InputKind::GradientMagnitude; });
}

TapNeeds ShaderLayout::tap_needs() const {
    TapNeeds n;
    if (spec.channels != 1) return n;
    const bool live = live_hidden > 0;
    const bool lit_volume = shading && (live || transfer_function);
    bool tapped[kTapCount] = {};
    const auto tap = [&](Offset o) { tapped[tap_of(o)] = true; };
    for (const FeatureInput& in : live ? spec.inputs() : std::vector<FeatureInput>{}) {
        if (in.kind == InputKind::Tap) tap(in.offset);
        if (in.kind == InputKind::GradientMagnitude)
            for (const Offset o : {Offset{1, 0, 0}, Offset{-1, 0, 0}, Offset{0, 1, 0},
                                   Offset{0, -1, 0}, Offset{0, 0, 1}, Offset{0, 0, -1}})
                tap(o);
    }
    const auto any = [&](int from, int to) {
        return std::find(tapped + from, tapped + to, true) != tapped + to;
    };
    n.value = tapped[0] || transfer_function || lit_volume;
    n.central = any(4, 7);
    n.forward = n.central || any(1, 4) || lit_volume;
    n.second = any(7, kTapCount);
    return n;
}

std::string generate_vertex_shader() {
    return compose_shader(shaders::kFullscreenVert, {});
}

std::string generate_fragment_shader(const ShaderLayout& layout, ShaderMode mode) {
    layout.spec.validate();
    if (mode == ShaderMode::ProbabilitySlice) {
        if (layout.live_hidden <= 0)
            throw std::invalid_argument("probability slice shader needs a live network");
        ShaderLayout unlit = layout;  // a slice is never shaded: no taps for lighting
        unlit.shading = false;
        return slice_shader(unlit);
    }
    return ray_cast_shader(layout);
}

}  // namespace volpaint
