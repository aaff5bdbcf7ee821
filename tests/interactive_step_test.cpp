// The renderer's step while the camera moves, and what a coarse or fine step does to the image.
#include "renderer/interactive_step.h"

#include <gtest/gtest.h>

namespace volpaint {
namespace {

TEST(InteractiveStep, RestingKeepsTheRequestedStep) {
    EXPECT_FLOAT_EQ(interactive_step(1.0f, 3.0f, false, 500, 66), 1.0f);
    // A finer step asked for on the command line survives every still frame.
    EXPECT_FLOAT_EQ(interactive_step(0.5f, 0.5f, false, 500, 66), 0.5f);
}

TEST(InteractiveStep, MovingCoarsensToFitTheBudgetWithinLimits) {
    EXPECT_FLOAT_EQ(interactive_step(1.0f, 1.0f, true, 132, 66), 2.0f);
    EXPECT_FLOAT_EQ(interactive_step(1.0f, 2.0f, true, 1000, 66), kMaxInteractiveStep);
    EXPECT_FLOAT_EQ(interactive_step(1.0f, 2.0f, true, 10, 66), 1.0f);  // never finer than rest
    EXPECT_FLOAT_EQ(interactive_step(0.5f, 0.5f, true, 33, 66), 0.5f);
    EXPECT_FLOAT_EQ(interactive_step(1.0f, 1.0f, true, 100, 0), 1.0f);  // no budget: no change
}

}  // namespace
}  // namespace volpaint
