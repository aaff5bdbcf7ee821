// The programs' command lines on CLI11 (common/base/cli.h): the conventions and helpers that are
// volpaint's own, with real argv arrays, and the renderer's options built on them.
#include "common/base/cli.h"

#include <gtest/gtest.h>

#include "common/base/version.h"
#include "renderer/cli_options.h"

namespace volpaint {
namespace {

// What a program's options struct holds, bound by an example program.
struct Example {
    int size = 3;
    std::string name;
    std::vector<std::string> tags;
    std::pair<float, float> range;
    bool quiet = false;
    std::string mode = "fast";
    std::string file;
};

// Declares an example program bound to `e` and parses `argv` (argv[0] the program's name).
bool parse_example(Example& e, std::vector<const char*> argv, std::string* help = nullptr) {
    cli::Program cli("example", "a test program");
    cli.app().add_option("FILE", e.file, "the file")->type_name("");
    cli.group("Things");
    cli::value(cli, "size", e.size, "N", "a number")->check(cli::positive());
    cli::value(cli, "name", e.name, "TEXT", "some text");
    cli::repeatable(cli, "tag", e.tags, "T", "a tag");
    cli.app().add_option("--range", e.range, "two values")->type_name("LO HI");
    cli.group("Testing and benchmarks");
    cli::flag(cli, "quiet", e.quiet, "a switch");
    cli::word(
        cli, "mode", {"fast", "slow"}, e.mode, [&e](const std::string& w) { e.mode = w; }, "how");
    if (help) *help = cli.help();
    return cli.parse(static_cast<int>(argv.size()), argv.data());
}

// The message of the std::invalid_argument parsing `argv` throws, or "" when none.
std::string error_of(std::vector<const char*> argv) {
    Example e;
    try {
        parse_example(e, std::move(argv));
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    return "";
}

TEST(CommandLine, BindsValuesRepeatsPairsAndThePositional) {
    Example e;
    ASSERT_TRUE(parse_example(e, {"example", "--name=abc", "--tag", "a", "in.nii", "--tag", "b",
                                  "--range", "-1", "2.5", "--quiet", "--size", "4", "--size=5"}));
    EXPECT_EQ(e.name, "abc");
    EXPECT_EQ(e.size, 5);                                     // the last of two
    EXPECT_EQ(e.tags, (std::vector<std::string>{"a", "b"}));  // one value each: in.nii is FILE
    EXPECT_EQ(e.file, "in.nii");
    EXPECT_EQ(e.range, (std::pair<float, float>{-1, 2.5f}));
    EXPECT_TRUE(e.quiet);
    Example defaults;
    ASSERT_TRUE(parse_example(defaults, {"example"}));
    EXPECT_EQ(defaults.size, 3);
    EXPECT_EQ(defaults.mode, "fast");
}

TEST(CommandLine, AnUnknownFlagNamesTheNearestKnownOnes) {
    EXPECT_EQ(error_of({"example", "--sise", "2"}), "unknown flag --sise; did you mean --size?");
    EXPECT_EQ(error_of({"example", "--nme=x"}), "unknown flag --nme; did you mean --name?");
    EXPECT_EQ(error_of({"example", "--zzzzzzzz"}), "unknown flag --zzzzzzzz (see --help)");
    EXPECT_EQ(error_of({"example", "a", "b"}), "unexpected argument 'b' (see --help)");
}

// CLI11 would read -quiet as -q -u -i -e -t and -help as -h: a help page and exit 0 where the
// user typed a long flag with one dash. Negative numbers stay values.
TEST(CommandLine, ALongFlagWithOneDashIsRefusedByName) {
    EXPECT_EQ(error_of({"example", "-quiet"}),
              "unknown flag -quiet (long flags take two dashes); did you mean --quiet?");
    EXPECT_EQ(error_of({"example", "-hlep"}),
              "unknown flag -hlep (long flags take two dashes); did you mean --help?");
    EXPECT_EQ(error_of({"example", "-zzzzzz"}),
              "unknown flag -zzzzzz (long flags take two dashes)");
    Example e;
    ASSERT_TRUE(parse_example(e, {"example", "--range", "-1", "-2.5", "-h"}) == false);
    EXPECT_EQ(error_of({"example", "--range", "-1", "-2.5"}), "");
}

TEST(CommandLine, NearestFlagsByEditDistance) {
    cli::Program cli("example", "a test program");
    bool on = false;
    cli::flag(cli, "strokes", on, "");
    cli::flag(cli, "stroke", on, "");
    cli::flag(cli, "stroke-width", on, "");
    cli::flag(cli, "serve", on, "");
    // Equally near: both, in the order declared.
    EXPECT_EQ(cli::nearest_flags(cli.app(), "--strokez"),
              (std::vector<std::string>{"--strokes", "--stroke"}));
    EXPECT_EQ(cli::nearest_flags(cli.app(), "--stroke-widht"),
              (std::vector<std::string>{"--stroke-width"}));
    EXPECT_EQ(cli::nearest_flags(cli.app(), "serv"), (std::vector<std::string>{"--serve"}));
    EXPECT_TRUE(cli::nearest_flags(cli.app(), "--window").empty());
}

TEST(CommandLine, MistakesNameTheFlag) {
    const auto names = [](std::vector<const char*> argv, const std::string& words) {
        const std::string error = error_of(std::move(argv));
        EXPECT_NE(error.find(words), std::string::npos) << "'" << error << "' lacks " << words;
    };
    names({"example", "--size", "many"}, "--size");
    names({"example", "--size", "2.5"}, "--size");
    names({"example", "--size", "0"}, "--size");  // not positive
    names({"example", "--name"}, "--name");       // no value
    names({"example", "--range", "1"}, "--range");
    names({"example", "--range", "1", "--quiet"}, "--range");
    names({"example", "--mode", "medium"}, "--mode");
    names({"example", "--mode", "medium"}, "medium");
}

TEST(CommandLine, HelpIsGroupedWithDefaultsAndStopsParsing) {
    Example e;
    std::string help;
    testing::internal::CaptureStdout();
    EXPECT_FALSE(parse_example(e, {"example", "-h"}, &help));
    EXPECT_EQ(testing::internal::GetCapturedStdout(), help);
    // help2man makes the SYNOPSIS from the first line.
    EXPECT_EQ(help.rfind("Usage: example [FILE] [options]\na test program\n", 0), 0u) << help;
    const std::size_t things = help.find("\nThings:\n");
    const std::size_t testing_group = help.find("\nTesting and benchmarks:\n");
    ASSERT_NE(things, std::string::npos) << help;
    ASSERT_LT(things, testing_group) << help;
    EXPECT_GT(help.find("--quiet"), testing_group) << help;
    EXPECT_LT(help.find("--range LO HI"), testing_group) << help;
    EXPECT_NE(help.find("a number (default: 3)"), std::string::npos) << help;
    EXPECT_NE(help.find("--tag T"), std::string::npos) << help;
    EXPECT_NE(help.find("a tag (repeatable)"), std::string::npos) << help;
    EXPECT_NE(help.find("--mode fast|slow"), std::string::npos) << help;
    EXPECT_NE(help.find("how (default: fast)"), std::string::npos) << help;
}

TEST(CommandLine, VersionStopsParsingAndNamesTheRevision) {
    Example e;
    testing::internal::CaptureStdout();
    EXPECT_FALSE(parse_example(e, {"example", "--version"}));
    const std::string text = testing::internal::GetCapturedStdout();
    EXPECT_EQ(text, "example " + version_text() + "\n");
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
        EXPECT_NE(std::string(e.what()).find("wayland"), std::string::npos) << e.what();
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
