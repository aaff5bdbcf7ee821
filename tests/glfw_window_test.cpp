// The GLFW start-up both windows share says why it failed in GLFW's own words (here the X11
// platform's), not a guess, and leaves no GLFW state behind: a second try fails the same way.
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "renderer/glfw_window.h"

namespace volpaint {
namespace {

// Sets an environment variable for one test, restoring it after.
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        value ? setenv(name, value, 1) : unsetenv(name);
    }
    ~ScopedEnv() { old_ ? setenv(name_, old_->c_str(), 1) : unsetenv(name_); }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

  private:
    const char* name_;
    std::optional<std::string> old_;
};

std::string failure_of(const GlfwWindowOptions& options) {
    try {
        GlfwWindow window(options);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST(GlfwWindow, NoDisplaySaysWhyInGlfwsWords) {
    ScopedEnv display("DISPLAY", nullptr);
    ScopedEnv wayland("WAYLAND_DISPLAY", nullptr);
    const std::string first = failure_of({.width = 32, .height = 32, .title = "test"});
    EXPECT_EQ(first.rfind("cannot initialise GLFW: ", 0), 0u) << first;
    EXPECT_NE(first.find("DISPLAY"), std::string::npos) << first;  // X11's reason names it
    EXPECT_EQ(failure_of({.width = 32, .height = 32, .title = "test"}), first);
}

TEST(GlfwWindow, UnreachableDisplayIsNamed) {
    ScopedEnv display("DISPLAY", ":65000");  // no X server listens there
    const std::string reason = failure_of({.width = 32, .height = 32, .title = "test"});
    EXPECT_NE(reason.find(":65000"), std::string::npos) << reason;
}

}  // namespace
}  // namespace volpaint
