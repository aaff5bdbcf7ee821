#pragma once
// Runs a program of the build as a person would, with a hard time limit, for tests of what it
// prints and how it exits; under GNU time where installed, for its peak memory.
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace volpaint::testing {

struct BinaryRun {
    int exit_code = -1;
    std::string output;  // stdout and stderr
    double seconds = 0;
    long max_rss_kb = -1;  // peak memory, where GNU time measured it
};

// `name` is a program of the build (or an absolute path); its output is read back from a file
// beside the test's scratch folder (which keeps the test's own files). A run past 60 s is killed
// (exit code 124).
inline BinaryRun run_binary(const std::string& name, const std::string& args) {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto out = std::filesystem::path(VOLPAINT_SCRATCH_DIR) /
                     (std::string(test->test_suite_name()) + "." + test->name() + ".output.txt");
    const std::string path =
        name.starts_with("/") ? name : std::string(VOLPAINT_BIN_DIR) + "/" + name;
    const std::string command = "timeout 60 " + path + " " + args + " >" + out.string() + " 2>&1";
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(command.c_str());
    BinaryRun run;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    run.output = text.str();
    return run;
}

// The same under /usr/bin/time -f %M where it is installed, filling max_rss_kb.
inline BinaryRun run_measured(const std::string& name, const std::string& args) {
    const std::string program = std::string(VOLPAINT_BIN_DIR) + "/" + name;
    if (!std::filesystem::exists("/usr/bin/time")) return run_binary(program, args);
    BinaryRun run = run_binary("/usr/bin/time", "-f 'max_rss_kb %M' " + program + " " + args);
    if (const auto at = run.output.rfind("max_rss_kb "); at != std::string::npos)
        run.max_rss_kb = std::stol(run.output.substr(at + 11));
    return run;
}

}  // namespace volpaint::testing
