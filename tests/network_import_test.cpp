#include <cmath>
#include <span>
#include <utility>

#include <gtest/gtest.h>

#include "common/features/normalisation.h"
#include "common/learning/network.h"

namespace volpaint {
namespace {

TEST(NetworkImport, ImportInvertsTheFoldedExport) {
    const Network trained(11, 8, 7);
    Normalisation norm;
    for (int i = 0; i < 11; ++i) {
        norm.offset.push_back(100.0f * i - 300.0f);
        norm.scale.push_back(1.0f / (0.5f + 40.0f * i));
    }
    const WeightSet exported = trained.export_folded(norm);
    Network resumed(11, 8, 99);  // another seed: every parameter must come from the import
    resumed.import_folded(exported, norm);
    const std::span<const float> a = trained.parameters(), b = std::as_const(resumed).parameters();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a[i], b[i], 1e-4f * (1 + std::fabs(a[i]))) << "parameter " << i;
    EXPECT_THROW(Network(11, 4, 1).import_folded(exported, norm), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
