#include "common/paint/paint_history.h"

namespace volpaint {

namespace {
bool ends_cover(const std::vector<std::size_t>& ends, std::size_t strokes) {
    return !ends.empty() && ends.back() == strokes;
}
}  // namespace

PaintHistory::PaintHistory(std::vector<Stroke> strokes, std::vector<std::size_t> action_ends,
                           PaintLayer& layer) {
    if (!ends_cover(action_ends, strokes.size())) {
        action_ends.clear();
        for (std::size_t i = 1; i <= strokes.size(); ++i) action_ends.push_back(i);
    }
    std::size_t begin = 0;
    for (const std::size_t end : action_ends) {
        add(layer, std::span(strokes).subspan(begin, end - begin), false);
        begin = end;
    }
}

std::span<const VoxelChange> PaintHistory::add(PaintLayer& layer, std::span<const Stroke> strokes,
                                               bool continue_action) {
    if (!continue_action || action_ends_.empty()) {
        action_ends_.push_back(strokes_.size());
        changes_.emplace_back();
    }
    const auto action = static_cast<std::int32_t>(action_ends_.size() - 1);
    std::vector<VoxelChange>& changes = changes_.back();
    const std::size_t first_new = changes.size();
    for (const Stroke& s : strokes) {
        strokes_.push_back(s);
        layer.apply(s, action, changes);
    }
    action_ends_.back() = strokes_.size();
    return std::span<const VoxelChange>(changes).subspan(first_new);
}

std::span<const VoxelChange> PaintHistory::paint(PaintLayer& layer, std::span<const Stroke> strokes,
                                                 bool continue_action) {
    redo_.clear();
    return add(layer, strokes, continue_action);
}

std::optional<std::vector<VoxelChange>> PaintHistory::undo(PaintLayer& layer) {
    if (!can_undo()) return std::nullopt;
    const std::size_t begin = action_ends_.size() > 1 ? action_ends_[action_ends_.size() - 2] : 0;
    redo_.emplace_back(strokes_.begin() + static_cast<std::ptrdiff_t>(begin), strokes_.end());
    strokes_.resize(begin);
    action_ends_.pop_back();
    std::vector<VoxelChange> changes = std::move(changes_.back());
    changes_.pop_back();
    layer.revert(changes);
    return changes;
}

std::optional<std::span<const VoxelChange>> PaintHistory::redo(PaintLayer& layer) {
    if (redo_.empty()) return std::nullopt;
    const std::vector<Stroke> action = std::move(redo_.back());
    redo_.pop_back();
    return add(layer, action, false);
}

void PaintHistory::freeze() {
    redo_.clear();
    changes_.clear();
}

}  // namespace volpaint
