// volpaint-trainer: paint, train, serve. For now it loads a volume and reports what it loaded.
#include <chrono>
#include <cstdio>
#include <exception>

#include "common/command_line.h"
#include "common/volume_io.h"
#include "common/volume_summary.h"

int main(int argc, char** argv) {
    using namespace volpaint;
    CommandLine cli("volpaint-trainer",
                    "Paint material / not material on slices; a network trains and is served.");
    cli.option("volume", "PATH",
               "volume to classify (.nii, .nii.gz, .hdr/.img, raw + .json sidecar)",
               "/usr/share/mricron/templates/ch2.nii.gz");
    cli.option("max-memory-mb", "MB", "refuse volumes larger than this in memory (0: half the RAM)",
               "0");
    cli.flag("reject-nonfinite", "refuse volumes with NaN/Inf voxels instead of replacing them");
    try {
        if (!cli.parse(argc, argv)) return 0;
        LoadOptions options;
        options.max_bytes =
            static_cast<std::uint64_t>(cli.get_double("max-memory-mb") * 1024 * 1024);
        if (cli.has("reject-nonfinite")) options.nonfinite = NonFinitePolicy::Reject;
        const auto start = std::chrono::steady_clock::now();
        const Volume volume = load_volume(cli.get("volume"), options);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        std::printf("%s\nloaded in %.1f ms\n", describe(volume).c_str(), ms);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volpaint-trainer: %s\n", e.what());
        return 1;
    }
    return 0;
}
