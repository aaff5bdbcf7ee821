#pragma once
// A benchmark program's main: a failure (bad flags, an unreadable volume) is one line on stderr
// naming the program, and exit status 1, never an uncaught exception.
#include <cstdio>
#include <exception>

namespace volpaint {

inline int run_bench_main(const char* program, int (*run)(int, char**), int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
        return 1;
    }
}

}  // namespace volpaint
