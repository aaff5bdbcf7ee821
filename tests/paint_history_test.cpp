// One material's paint as undoable actions (common/paint/paint_history.h): undo reverts an
// action's voxels, redo paints it again, new paint clears the redo list, a drag is one group.
#include <gtest/gtest.h>

#include "common/paint/paint_history.h"

namespace volpaint {
namespace {

Stroke dab(std::int64_t x, Paint paint = Paint::Material) {
    return {.axis = 2, .center = {x, 4, 0}, .radius = 0, .paint = paint};
}

struct Painted {
    PaintLayer layer{Dims{16, 8, 1}};
    PaintHistory history;
    void paint(std::initializer_list<Stroke> strokes, bool continue_action = false) {
        history.paint(layer, std::vector<Stroke>(strokes), continue_action);
    }
};

TEST(PaintHistory, UndoRevertsTheLastActionOnly) {
    Painted p;
    p.paint({dab(1)});
    p.paint({dab(2, Paint::Background)});
    p.paint({dab(1, Paint::Background)});  // repaints a voxel of the first action
    ASSERT_TRUE(p.history.undo(p.layer));
    EXPECT_EQ(p.layer.at(1, 4, 0), Paint::Material);  // the first action's paint is back
    EXPECT_EQ(p.layer.at(2, 4, 0), Paint::Background);
    EXPECT_EQ(p.history.strokes().size(), 2u);
    EXPECT_EQ(p.history.action_ends(), (std::vector<std::size_t>{1, 2}));
    const auto reverted = p.history.undo(p.layer);
    ASSERT_TRUE(reverted);
    ASSERT_EQ(reverted->size(), 1u);
    EXPECT_EQ((*reverted)[0].index, 4 * 16 + 2);
    EXPECT_EQ(p.layer.at(2, 4, 0), Paint::None);
    ASSERT_TRUE(p.history.undo(p.layer));
    EXPECT_FALSE(p.history.undo(p.layer));  // nothing left
    EXPECT_EQ(p.layer.count(Paint::Material) + p.layer.count(Paint::Background), 0);
}

TEST(PaintHistory, RedoPaintsTheUndoneActionsBackNewestFirst) {
    Painted p;
    p.paint({dab(1)});
    p.paint({dab(2), dab(3)});
    ASSERT_TRUE(p.history.undo(p.layer));
    ASSERT_TRUE(p.history.undo(p.layer));
    EXPECT_TRUE(p.history.can_redo());
    const auto first = p.history.redo(p.layer);
    ASSERT_TRUE(first);
    EXPECT_EQ(first->size(), 1u);  // the voxel of dab(1)
    EXPECT_EQ(p.layer.at(1, 4, 0), Paint::Material);
    EXPECT_EQ(p.layer.at(2, 4, 0), Paint::None);
    ASSERT_TRUE(p.history.redo(p.layer));
    EXPECT_EQ(p.layer.at(3, 4, 0), Paint::Material);
    EXPECT_EQ(p.history.action_ends(), (std::vector<std::size_t>{1, 3}));  // still two actions
    EXPECT_FALSE(p.history.redo(p.layer));
}

TEST(PaintHistory, NewPaintClearsRedo) {
    Painted p;
    p.paint({dab(1)});
    p.paint({dab(2)});
    ASSERT_TRUE(p.history.undo(p.layer));
    p.paint({dab(5)});
    EXPECT_FALSE(p.history.can_redo());
    EXPECT_FALSE(p.history.redo(p.layer));
    EXPECT_EQ(p.layer.at(2, 4, 0), Paint::None);
}

TEST(PaintHistory, ADragIsOneGroupUndoneWhole) {
    Painted p;
    p.paint({dab(1)});
    p.paint({dab(4)});
    p.paint({dab(5), dab(6)}, true);  // the next frames of the same drag
    EXPECT_EQ(p.history.actions(), 2u);
    // Each action's voxels carry its index as their stroke: one sample group per action.
    EXPECT_EQ(p.layer.stroke_at(4 * 16 + 4), 1);
    EXPECT_EQ(p.layer.stroke_at(4 * 16 + 6), 1);
    ASSERT_TRUE(p.history.undo(p.layer));
    for (std::int64_t x : {4, 5, 6}) EXPECT_EQ(p.layer.at(x, 4, 0), Paint::None) << x;
    EXPECT_EQ(p.layer.at(1, 4, 0), Paint::Material);
}

TEST(PaintHistory, ASavedHistoryReplaysIntoTheSameGroups) {
    const std::vector<Stroke> strokes = {dab(1), dab(2), dab(3)};
    PaintLayer layer(Dims{16, 8, 1});
    PaintHistory history(strokes, {1, 3}, layer);
    EXPECT_EQ(history.actions(), 2u);
    EXPECT_EQ(layer.count(Paint::Material), 3);
    ASSERT_TRUE(history.undo(layer));
    EXPECT_EQ(layer.count(Paint::Material), 1);  // the second action held two strokes
    // Ends that do not cover the strokes (an older session): one action per stroke.
    PaintLayer other(Dims{16, 8, 1});
    EXPECT_EQ(PaintHistory(strokes, {}, other).actions(), 3u);
    PaintLayer third(Dims{16, 8, 1});
    EXPECT_EQ(PaintHistory(strokes, {2}, third).actions(), 3u);
}

TEST(PaintHistory, AFrozenHistoryKeepsItsStrokesButUndoesNothing) {
    Painted p;
    p.paint({dab(1)});
    p.paint({dab(2)});
    ASSERT_TRUE(p.history.undo(p.layer));
    p.history.freeze();
    EXPECT_FALSE(p.history.can_undo());
    EXPECT_FALSE(p.history.undo(p.layer));
    EXPECT_FALSE(p.history.redo(p.layer));
    EXPECT_EQ(p.history.strokes().size(), 1u);
    EXPECT_EQ(p.layer.at(1, 4, 0), Paint::Material);
}

}  // namespace
}  // namespace volpaint
