// --memory-budget: the sizes it takes, the default, and the line programs print at start-up.
#include <stdexcept>

#include <gtest/gtest.h>

#include "common/volume/memory_budget.h"
#include "common/volume/volume_load_flags.h"
#include "renderer/cli_options.h"

namespace volpaint {
namespace {

TEST(MemoryBudget, SizesInBytesAndPowersOf1024) {
    EXPECT_EQ(parse_memory_size("1000"), 1000u);
    EXPECT_EQ(parse_memory_size("512M"), std::uint64_t{512} << 20);
    EXPECT_EQ(parse_memory_size("2G"), std::uint64_t{2} << 30);
    EXPECT_EQ(parse_memory_size("64MiB"), std::uint64_t{64} << 20);
    EXPECT_EQ(parse_memory_size("3gb"), std::uint64_t{3} << 30);
    EXPECT_EQ(parse_memory_size("8k"), std::uint64_t{8} << 10);
    EXPECT_EQ(parse_memory_size("1T"), std::uint64_t{1} << 40);
    for (const char* bad : {"", "M", "0", "12X", "1.5G", "-1G", "2 G", "1iB", "99999999999T"})
        EXPECT_THROW(parse_memory_size(bad), std::invalid_argument) << bad;
}

TEST(MemoryBudget, DefaultAndGivenLines) {
    EXPECT_EQ(memory_budget_line({.memory_budget = std::uint64_t{512} << 20}),
              "memory budget: 512 MiB (--memory-budget)");
    EXPECT_EQ(memory_budget_line({}),
              "memory budget: " + std::to_string(default_memory_budget() >> 20) + " MiB (default)");
    EXPECT_GT(default_memory_budget(), 0u);
    EXPECT_EQ(memory_budget_of({}), default_memory_budget());
}

TEST(MemoryBudget, TheRendererTakesTheFlag) {
    EXPECT_EQ(parse_cli({"--memory-budget", "2G"}).load.memory_budget, std::uint64_t{2} << 30);
    EXPECT_EQ(parse_cli({}).load.memory_budget, 0u);
    EXPECT_THROW(parse_cli({"--memory-budget", "lots"}), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
