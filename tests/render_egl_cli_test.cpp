// volpaint-renderer --context egl as a user runs it: the same picture as --context osmesa, and
// where no EGL display can be made a non-zero exit naming EGL and why, not a silent fallback.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "scratch_dir.h"

namespace volpaint {
namespace {

struct RendererRun {
    int exit_code = -1;
    std::string output;  // stdout and stderr
};

// `environment` goes before the command (e.g. "VAR=value"); output is read back from `dir`.
RendererRun run_renderer(const std::filesystem::path& dir, const std::string& environment,
                         const std::string& args) {
    const auto out = dir / "output.txt";
    const std::string command = environment + " timeout 60 " + VOLPAINT_BIN_DIR +
                                "/volpaint-renderer " + args + " >" + out.string() + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

std::string file_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

const std::string kScene = "--phantom 24 --band 70 135 --width 48 --height 40 --frames 1";

TEST(RendererEgl, ContextEglWritesTheImageOsMesaWrites) {
    const auto dir = testing::scratch_dir();
    const RendererRun egl =
        run_renderer(dir, "", kScene + " --context egl --out " + (dir / "egl").string());
    if (egl.exit_code != 0 && egl.output.find("EGL: no display") != std::string::npos)
        GTEST_SKIP() << egl.output;
    ASSERT_EQ(egl.exit_code, 0) << egl.output;
    EXPECT_NE(egl.output.find("| EGL "), std::string::npos) << egl.output;
    const RendererRun osmesa =
        run_renderer(dir, "", kScene + " --context osmesa --out " + (dir / "osmesa").string());
    ASSERT_EQ(osmesa.exit_code, 0) << osmesa.output;
    EXPECT_EQ(osmesa.output.find("EGL"), std::string::npos) << osmesa.output;
    // One renderer, one llvmpipe: the PNG files are identical, not merely close.
    const std::string a = file_bytes(dir / "egl_0000.png"), b = file_bytes(dir / "osmesa_0000.png");
    EXPECT_GT(a.size(), 100u);
    EXPECT_EQ(a, b);
}

// glvnd reads its vendor list from this variable: naming no file leaves EGL without a driver,
// the situation of a machine without Mesa's or NVIDIA's EGL library.
TEST(RendererEgl, NoEglDisplayFailsNamingEglAndTheReason) {
    const auto dir = testing::scratch_dir();
    const RendererRun run =
        run_renderer(dir, "__EGL_VENDOR_LIBRARY_FILENAMES=" + (dir / "none").string(),
                     kScene + " --context egl --out " + (dir / "x").string());
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("volpaint-renderer: EGL: no display could be made"),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("device platform: "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("surfaceless platform: "), std::string::npos) << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x_0000.png"));
}

}  // namespace
}  // namespace volpaint
