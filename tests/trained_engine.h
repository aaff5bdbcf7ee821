#pragma once
// An engine with weights for the export tests: a phantom painted with one disk of each paint and
// trained until its first weights.
#include <chrono>
#include <memory>

#include <gtest/gtest.h>

#include "trainer/engine/engine.h"

namespace volpaint::test {

// A phantom head painted with one disk of each paint and trained until its first weights.
inline std::unique_ptr<Engine> trained_engine(std::shared_ptr<const Volume> volume) {
    auto engine = std::make_unique<Engine>(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    const Dims d = volume->dims();
    engine->paint(Stroke{
        .axis = 2, .center = {d.x / 2, d.y / 2, d.z / 2}, .radius = 3, .paint = Paint::Material});
    engine->paint(
        Stroke{.axis = 2, .center = {2, 2, d.z / 2}, .radius = 2, .paint = Paint::Background});
    engine->start_training();
    EXPECT_TRUE(engine->wait_for_new_weights(0, std::chrono::seconds(30)));
    engine->pause_training();
    engine->refresh_weights();
    return engine;
}

}  // namespace volpaint::test
