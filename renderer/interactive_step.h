#pragma once
// How coarse the ray step may get while the camera moves: frames stay within a time budget during
// a drag, and full quality returns as soon as the camera stops.

namespace volpaint {

// The largest step, in voxels, a moving camera may take (opacity is corrected for the step).
inline constexpr float kMaxInteractiveStep = 4.0f;

// The step for the next frame. At rest: `rest`, the step the user asked for (1 or finer). While
// moving: the current step scaled by how far the last frame overran the budget, never finer than
// `rest` and never coarser than kMaxInteractiveStep.
float interactive_step(float rest, float current, bool moving, double last_ms, double budget_ms);

}  // namespace volpaint
