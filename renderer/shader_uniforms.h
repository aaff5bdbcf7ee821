#pragma once
// Uniform names, in one place for the GLSL generator and the renderer that sets them. The
// generator's own declarations (materials, network) are written with these constants;
// renderer/shaders/*.glsl and the feature code of shader_generator.cpp spell the names out, and
// tests/shader_composer_test.cpp checks that the uniforms the generated shaders declare are
// exactly the ones VolumeUniforms looks up. GLSL that reads a uniform names it as declared: the
// compiler checks those uses.
#include <string>

namespace volpaint::uniform {

// The volume and the network's inputs.
inline constexpr const char* kVoxel = "uVoxel";
inline constexpr const char* kHalfInvSpacing = "uHalfInvSpacing";
inline constexpr const char* kPosScale = "uPosScale";
inline constexpr const char* kPosOffset = "uPosOffset";
inline constexpr const char* kTaps = "uTaps";  // + texture index: uTaps0 .. uTaps3
inline constexpr const char* kColour = "uColour";
inline constexpr const char* kTapLo = "uTapLo";
inline constexpr const char* kTapRange = "uTapRange";

// Materials.
inline constexpr const char* kLiveColour = "uLiveColour";
inline constexpr const char* kBaked = "uBaked";              // + material index
inline constexpr const char* kBakedColour = "uBakedColour";  // + material index
inline constexpr const char* kLiveRamp = "uLiveRamp";        // lo, 1 / (hi - lo)
inline constexpr const char* kBakedRamp = "uBakedRamp";      // + material index
inline constexpr const char* kTransfer = "uTransfer";
inline constexpr const char* kTransferRange = "uTransferRange";

// The live network.
inline constexpr const char* kW1 = "uW1";
inline constexpr const char* kB1 = "uB1";
inline constexpr const char* kW2 = "uW2";
inline constexpr const char* kB2 = "uB2";
inline constexpr const char* kPosLo = "uPosLo";  // the weights' position box (position_box.h)
inline constexpr const char* kPosHi = "uPosHi";

// The ray march (shaders/raycast.frag.glsl, shaders/lighting.glsl).
inline constexpr const char* kInvViewProj = "uInvViewProj";
inline constexpr const char* kViewport = "uViewport";  // also the text overlay's
inline constexpr const char* kBoxMin = "uBoxMin";
inline constexpr const char* kBoxMax = "uBoxMax";
inline constexpr const char* kTexScale = "uTexScale";
inline constexpr const char* kTexOffset = "uTexOffset";
inline constexpr const char* kStep = "uStep";
inline constexpr const char* kJitter = "uJitter";
inline constexpr const char* kMaxSteps = "uMaxSteps";
inline constexpr const char* kCut0 = "uCut0";
inline constexpr const char* kCut1 = "uCut1";
inline constexpr const char* kBackground = "uBackground";
inline constexpr const char* kLight = "uLight";
inline constexpr const char* kGradientRamp = "uGradientRamp";
inline constexpr const char* kOccupancy = "uOccupancy";
inline constexpr const char* kBrickCount = "uBrickCount";
inline constexpr const char* kBrickScale = "uBrickScale";
inline constexpr const char* kSkipEmpty = "uSkipEmpty";

// The probability slice (shaders/slice.frag.glsl).
inline constexpr const char* kSlice = "uSlice";

// The text overlay (shaders/overlay.*.glsl).
inline constexpr const char* kTextColour = "uTextColour";

// The name of one of several numbered uniforms: indexed(kTaps, 2) is "uTaps2".
inline std::string indexed(const char* base, int index) {
    return std::string(base).append(std::to_string(index));
}

}  // namespace volpaint::uniform
