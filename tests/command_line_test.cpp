// The flag parser both programs use, and the renderer's options built on it.
#include "common/base/command_line.h"

#include <gtest/gtest.h>

#include "common/base/version.h"
#include "renderer/cli_options.h"

namespace volpaint {
namespace {

CommandLine example() {
    CommandLine cli("example", "a test program");
    cli.option("size", "N", "a number", "3");
    cli.option("name", "TEXT", "some text");
    cli.option("tag", "T", "repeatable", std::nullopt, true);
    cli.option_with_values("range", 2, "LO HI", "two values");
    cli.flag("quiet", "a switch");
    return cli;
}

TEST(CommandLine, ValuesDefaultsRepeatsAndPairs) {
    CommandLine cli = example();
    ASSERT_TRUE(
        cli.parse({"--name=abc", "--tag", "a", "--tag", "b", "--range", "-1", "2.5", "--quiet"}));
    EXPECT_EQ(cli.get("name"), "abc");
    EXPECT_EQ(cli.get_int("size"), 3);  // the default
    EXPECT_EQ(cli.get_all("tag"), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(cli.get_all("range"), (std::vector<std::string>{"-1", "2.5"}));
    EXPECT_TRUE(cli.has("quiet"));
    EXPECT_FALSE(cli.has("size"));
}

TEST(CommandLine, MistakesNameTheFlag) {
    const auto fails_with = [](std::vector<std::string> args, const std::string& words) {
        CommandLine cli = example();
        try {
            cli.parse(args);
            cli.get_int("size");
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
            return;
        }
        ADD_FAILURE() << "no error for " << words;
    };
    fails_with({"--bogus"}, "--bogus");
    fails_with({"--name"}, "--name needs a value");
    fails_with({"--range", "1"}, "--range needs 2 values");
    fails_with({"--range=1", "2"}, "--range needs 2 values");
    fails_with({"--quiet=1"}, "--quiet takes no value");
    fails_with({"stray"}, "'stray'");
    fails_with({"--size", "2.5"}, "--size expects an integer");
}

TEST(CommandLine, OnePositionalWhenDeclared) {
    CommandLine cli = example();
    cli.positional("HOST:PORT", "where to connect");
    ASSERT_TRUE(cli.parse({"--quiet", "example.org:80"}));
    EXPECT_EQ(cli.get("HOST:PORT"), "example.org:80");
    CommandLine twice = example();
    twice.positional("HOST:PORT", "where to connect");
    EXPECT_THROW(twice.parse({"a:1", "b:2"}), std::invalid_argument);
    CommandLine as_flag = example();
    as_flag.positional("HOST:PORT", "where to connect");
    EXPECT_THROW(as_flag.parse({"--HOST:PORT", "a:1"}), std::invalid_argument);
}

TEST(CommandLine, HelpStopsParsing) {
    CommandLine cli = example();
    testing::internal::CaptureStdout();
    EXPECT_FALSE(cli.parse({"-h"}));
    const std::string help = testing::internal::GetCapturedStdout();
    EXPECT_NE(help.find("--range LO HI"), std::string::npos) << help;
    EXPECT_NE(help.find("(default: 3)"), std::string::npos) << help;
}

TEST(CommandLine, VersionStopsParsingAndNamesTheRevision) {
    CommandLine cli = example();
    testing::internal::CaptureStdout();
    EXPECT_FALSE(cli.parse({"--version"}));
    const std::string text = testing::internal::GetCapturedStdout();
    EXPECT_EQ(text.rfind("example " + version_text() + "\n", 0), 0u) << text;
    EXPECT_NE(text.find(" (git "), std::string::npos) << text;
}

TEST(RendererOptions, DefaultsComeFromTheStructs) {
    const CliOptions o = parse_cli({});
    const CliOptions fresh;
    EXPECT_EQ(o.camera.azimuth_deg, fresh.camera.azimuth_deg);
    EXPECT_EQ(o.camera.distance, fresh.camera.distance);
    EXPECT_EQ(o.settings.step_voxels, fresh.settings.step_voxels);
    EXPECT_EQ(o.width, 512);
    EXPECT_EQ(o.frames, -1);
    EXPECT_FALSE(o.band_network);
}

TEST(RendererOptions, EveryKindOfFlag) {
    const CliOptions o =
        parse_cli({"--offscreen", "--frames", "4", "--band", "10", "20", "--hidden", "6", "--cut",
                   "1,0,0,0.5", "--cut", "0,1,0,0", "--azimuth", "30", "--no-jitter"});
    EXPECT_TRUE(o.offscreen);
    EXPECT_EQ(o.frames, 4);
    EXPECT_TRUE(o.band_network);
    EXPECT_FLOAT_EQ(o.band_lo, 10);
    EXPECT_FLOAT_EQ(o.band_hi, 20);
    EXPECT_EQ(o.band_hidden, 6);
    ASSERT_EQ(o.settings.cuts.size(), 2u);
    EXPECT_FLOAT_EQ(o.settings.cuts[0].offset, 0.5f);
    EXPECT_FLOAT_EQ(o.camera.azimuth_deg, 30);
    EXPECT_FALSE(o.settings.jitter);
}

TEST(RendererOptions, ConflictsAndRangesAreRefused) {
    EXPECT_THROW(parse_cli({"--connect", "h:1", "--weights", "w.json"}), std::invalid_argument);
    EXPECT_THROW(parse_cli({"--band", "1", "2", "--weights", "w.json"}), std::invalid_argument);
    EXPECT_THROW(parse_cli({"--cut", "1,0,0,0", "--cut", "0,1,0,0", "--cut", "0,0,1,0"}),
                 std::invalid_argument);
    EXPECT_THROW(parse_cli({"--cut", "1,0"}), std::invalid_argument);
    EXPECT_THROW(parse_cli({"--step", "2"}), std::invalid_argument);
    EXPECT_THROW(parse_cli({"--frames", "0"}), std::invalid_argument);
    EXPECT_THROW(parse_cli({"--band", "a", "2"}), std::invalid_argument);
}

TEST(RendererOptions, ContextIsChosenOrResolvedFromTheDisplay) {
    EXPECT_EQ(parse_cli({}).context, ContextKind::Auto);
    EXPECT_EQ(parse_cli({"--context", "egl"}).context, ContextKind::Egl);
    EXPECT_EQ(parse_cli({"--context=osmesa"}).context, ContextKind::OsMesa);
    EXPECT_EQ(parse_cli({"--context", "glfw"}).context, ContextKind::Glfw);
    try {
        parse_cli({"--context", "wayland"});
        ADD_FAILURE() << "--context wayland accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("--context"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'wayland'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(parse_cli({"--offscreen", "--context", "glfw"}), std::invalid_argument);
    // auto is what the renderer always did: a window when there is a display to open it on.
    EXPECT_EQ(resolve_context(ContextKind::Auto, false, ":1"), ContextKind::Glfw);
    EXPECT_EQ(resolve_context(ContextKind::Auto, true, ":1"), ContextKind::OsMesa);
    EXPECT_EQ(resolve_context(ContextKind::Auto, false, nullptr), ContextKind::OsMesa);
    EXPECT_EQ(resolve_context(ContextKind::Auto, false, ""), ContextKind::OsMesa);
    EXPECT_EQ(resolve_context(ContextKind::Egl, false, ":1"), ContextKind::Egl);
}

}  // namespace
}  // namespace volpaint
