#pragma once
// The trainer's window (GLFW + Dear ImGui + OpenGL 3.3 core): three linked slicers to paint on,
// their classified slices, and a panel for materials, brush, features, training and the server.
#include <functional>
#include <memory>
#include <string>

namespace volpaint {

class Engine;

struct WindowOptions {
    int width = 1280, height = 800;
    std::string session_path = "volpaint-session.vps";  // saved here, and autosaved
    double autosave_seconds = 5;
    std::string volume_path, volume_hash;  // recorded in saved sessions
    // Test hooks: quit after this many seconds (0: never), then save a screenshot (PNG) and write
    // one line per frame with its milliseconds.
    double exit_after_seconds = 0;
    std::string screenshot_path;
    std::string frame_log_path;
    bool print_layout = false;  // print each slicer's image rectangle once it is known
};

struct WindowHooks {
    std::function<void(const Engine&)> weights_changed;  // e.g. publish to the server
    std::function<std::string()> server_status;          // one line for the panel
    std::function<void(const Engine&)> scene_changed;    // materials or spec changed
};

// Runs until the window closes (or the exit hook fires). Throws std::runtime_error when no window
// can be opened (no display).
void run_trainer_window(std::unique_ptr<Engine>& engine, const WindowOptions& options,
                        const WindowHooks& hooks);

}  // namespace volpaint
