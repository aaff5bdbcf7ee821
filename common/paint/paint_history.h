#pragma once
// One material's paint as a history of user actions (a click, or one drag): the strokes in the
// order they were painted, which strokes make up each action, what each action changed (so undo
// reverts exactly those voxels) and the actions undone since, for redo. It paints onto the
// material's PaintLayer, which the caller keeps, and hands back the voxels each step changed, so
// the caller updates its training samples for those alone.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "common/paint/paint_layer.h"
#include "common/paint/strokes.h"

namespace volpaint {

class PaintHistory {
  public:
    PaintHistory() = default;
    // A saved history painted onto the empty `layer`: action k is strokes[ends[k-1], ends[k]).
    // Ends that do not cover the strokes (an older or foreign session) give one action per stroke.
    PaintHistory(std::vector<Stroke> strokes, std::vector<std::size_t> action_ends,
                 PaintLayer& layer);

    const std::vector<Stroke>& strokes() const { return strokes_; }
    // strokes()[action_ends()[k-1], action_ends()[k]) is action k: what sessions store.
    const std::vector<std::size_t>& action_ends() const { return action_ends_; }
    std::size_t actions() const { return action_ends_.size(); }
    bool can_undo() const { return !changes_.empty(); }  // never after freeze()
    bool can_redo() const { return !redo_.empty(); }

    // Paints `strokes` onto `layer` as a new action, or with continue_action as more of the last
    // one (the next frames of a drag); the strokes' voxels carry the action's index as their
    // stroke id, so one action is one sample group. Clears what could be redone. Returns the
    // voxels changed (valid until the history changes again).
    std::span<const VoxelChange> paint(PaintLayer& layer, std::span<const Stroke> strokes,
                                       bool continue_action);
    // Takes the last action back off `layer`; returns the voxels it put back, or nothing when
    // there is no action (or the history is frozen).
    std::optional<std::vector<VoxelChange>> undo(PaintLayer& layer);
    // Paints the newest undone action again, as a new action; the rest stay redoable. Returns
    // the voxels changed, or nothing when there is nothing to redo.
    std::optional<std::span<const VoxelChange>> redo(PaintLayer& layer);
    // A frozen material is never undone: its changes and redo list are dropped (the strokes and
    // actions stay, for the session).
    void freeze();

  private:
    std::span<const VoxelChange> add(PaintLayer& layer, std::span<const Stroke> strokes,
                                     bool continue_action);

    std::vector<Stroke> strokes_;
    std::vector<std::size_t> action_ends_;
    std::vector<std::vector<VoxelChange>> changes_;  // per action
    std::vector<std::vector<Stroke>> redo_;          // undone actions, newest last
};

}  // namespace volpaint
