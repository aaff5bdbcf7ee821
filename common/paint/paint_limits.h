#pragma once
// The bounds on what one trainer holds and reads, each declared once here and checked by every
// reader and writer of what it bounds (sessions, stroke files, the engine, the window, the wire),
// before anything is built for what it refuses. The reasons for each number are beside it.
#include <cstddef>
#include <cstdint>
#include <string>

namespace volpaint {

// The most materials a scene, a session, a run of stroke files and the wire may hold. A renderer
// evaluates the live material in its fragment shader and bakes every frozen one into a texture of
// its own, one texture unit each (renderer/components/baked_materials.h: units 4 to 11, after the
// tap textures and before the transfer function's, within the 16 that OpenGL 3.3 guarantees a
// fragment shader), so it shows 8 frozen materials and the live one; a tenth would be refused by
// every renderer. Each material also keeps its paint on the trainer, 5 bytes a voxel (35 MB on
// Colin27, 670 MB on a 512^3 volume). The label map's uint8 (255 labels) is not what binds.
inline constexpr std::size_t kMaxMaterials = 9;
// "at most 9 materials (a renderer bakes 8 frozen ones and evaluates the live one)": the reason
// every refusal of a tenth material gives.
std::string material_limit_reason();

// The most strokes a stroke file, a session and the engine (all materials together) hold. A
// person's drag paints one dab a frame: an hour of dragging at 30 frames a second is 108 000.
// Each stroke costs about 2 KB while its file is parsed, and its voxels once painted; the cap
// keeps a session's document under its 16 MiB (common/session/session.cpp).
inline constexpr std::size_t kMaxStrokes = std::size_t(1) << 17;
// A stroke file's size: kMaxStrokes strokes of about 90 bytes fit. Nesting: kMaxJsonDepth
// (common/base/json_limits.h).
inline constexpr std::size_t kMaxStrokeFileBytes = std::size_t(16) << 20;

// The most voxels one material may have painted, hence the most training samples it holds: a
// fully painted Colin27 (7.1 M voxels) fits, a fully painted 512^3 (134 M) is refused. Each
// sample costs the engine about samples_bytes_per_voxel (scripts/bench.sh samples) once painted.
inline constexpr std::int64_t kMaxPaintedVoxels = std::int64_t(1) << 23;
// "N painted voxels, more than the 8388608 training samples one material may have", or "" when
// `painted` is within kMaxPaintedVoxels.
std::string painted_voxels_problem(std::int64_t painted);

}  // namespace volpaint
