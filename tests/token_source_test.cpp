#include "protocol/token_source.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/scratch_dir.h"

namespace volpaint::protocol {
namespace {

// In `dir`: scratch_dir() empties the test's folder each time it is called.
std::string write_token_file(const std::filesystem::path& dir, const std::string& name,
                             const std::string& text) {
    const auto path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
}

TEST(TokenSource, FileThenFlagThenEnvironment) {
    const auto file =
        write_token_file(testing::scratch_dir(), "token", "s3cret\r\nsecond line ignored\n");
    EXPECT_EQ(resolve_token(std::nullopt, file, "from-env"), "s3cret");
    EXPECT_EQ(resolve_token("from-flag", std::nullopt, "from-env"), "from-flag");
    EXPECT_EQ(resolve_token(std::nullopt, std::nullopt, "from-env"), "from-env");
    EXPECT_EQ(resolve_token(std::nullopt, std::nullopt, ""), std::nullopt);
    EXPECT_EQ(resolve_token(std::nullopt, std::nullopt, std::nullopt), std::nullopt);
}

TEST(TokenSource, BadFilesAreRefusedByName) {
    const auto dir = testing::scratch_dir();
    const auto empty = write_token_file(dir, "empty-token", "\n");
    const auto missing = (dir / "no-such-token").string();
    for (const auto& path : {empty, missing}) {
        try {
            resolve_token(std::nullopt, path, std::nullopt);
            ADD_FAILURE() << "accepted " << path;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(resolve_token("a", empty, std::nullopt), std::invalid_argument);
}

TEST(TokenSource, CommandLineReadsTheFile) {
    const auto file = write_token_file(testing::scratch_dir(), "cli-token", "from-file\n");
    cli::Program cli("probe", "test");
    TokenFlags flags;
    declare_token_options(cli, flags, "the trainer's access");
    const char* argv[] = {"probe", "--token-file", file.c_str()};
    ASSERT_TRUE(cli.parse(3, argv));
    EXPECT_EQ(resolve_token(flags), "from-file");
}

}  // namespace
}  // namespace volpaint::protocol
