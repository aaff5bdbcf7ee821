#include "trainer/trainer_window.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "common/feature_spec_text.h"
#include "common/png_writer.h"
#include "common/session.h"
#include "trainer/engine.h"
#include "trainer/exports.h"
#include "trainer/slicer_view.h"

namespace volpaint {

namespace {

using Clock = std::chrono::steady_clock;

struct GlfwSession {
    GlfwSession() {
        if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (no display?)");
    }
    ~GlfwSession() { glfwTerminate(); }
};

struct Window {
    GLFWwindow* handle = nullptr;
    Window(int w, int h, const char* title) {
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        handle = glfwCreateWindow(w, h, title, nullptr, nullptr);
        if (!handle)
            throw std::runtime_error("cannot open a window with an OpenGL 3.3 core context");
        glfwMakeContextCurrent(handle);
        glfwSwapInterval(1);
    }
    ~Window() { glfwDestroyWindow(handle); }
};

struct ImGuiSession {
    explicit ImGuiSession(GLFWwindow* w) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; no imgui.ini beside the data
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(w, true);
        ImGui_ImplOpenGL3_Init("#version 330 core");
    }
    ~ImGuiSession() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
};

enum class Tool { Brush, Eraser };

// Dear ImGui 1.86 (Debian's) has no SeparatorText; its keys are GLFW key codes.
void section(const char* title) {
    ImGui::Spacing();
    ImGui::Separator();
    ImGui::TextColored({0.95f, 0.7f, 0.85f, 1}, "%s", title);
}

// Everything the window remembers between frames.
struct UiState {
    std::array<SlicerView, 3> slicers;
    std::array<std::int64_t, 3> cursor{};  // the voxel where the three planes meet
    Paint paint = Paint::Material;
    Tool tool = Tool::Brush;
    float brush_radius = 3;
    ClassifiedView view = ClassifiedView::SideBySide;
    std::size_t shown_material = 0;  // whose classification the slicers show
    FeatureSpec pending_spec;
    int pending_hidden = 8;
    std::string message;
    bool unsaved = false;
    Clock::time_point last_save = Clock::now();
    char name_edit[64] = {};
    std::array<ImVec2, 3> printed_layout{};
};

void mark_all(UiState& ui, bool paint, bool classified) {
    for (auto& s : ui.slicers) {
        s.paint_dirty |= paint;
        s.classified_dirty |= classified;
    }
}

void set_cursor(UiState& ui, const std::array<std::int64_t, 3>& voxel) {
    ui.cursor = voxel;
    for (auto& s : ui.slicers) {
        if (s.index != voxel[s.axis]) {
            s.index = voxel[s.axis];
            s.paint_dirty = s.classified_dirty = true;
        }
    }
}

void save(Engine& engine, UiState& ui, const WindowOptions& options) {
    try {
        save_session(options.session_path,
                     engine.to_session(options.volume_path, options.volume_hash));
        ui.message = "saved " + options.session_path;
        ui.unsaved = false;
    } catch (const std::exception& e) {
        ui.message = e.what();
    }
    ui.last_save = Clock::now();
}

// Paints dabs from the last drag position to this one, so a fast stroke leaves no gaps; a drag is
// one action for undo.
void paint_drag(Engine& engine, UiState& ui, SlicerView& s, ImVec2 screen, Paint paint) {
    const ImVec2 p = s.plane_at(engine, screen);
    const bool continuing = s.last_dab.has_value();
    const ImVec2 from = s.last_dab.value_or(p);
    const float dx = p.x - from.x, dy = p.y - from.y;
    const float step = std::max(0.5f, ui.brush_radius * 0.5f);
    const float distance = std::sqrt(dx * dx + dy * dy);
    if (continuing && distance < step) return;  // a held, resting mouse adds nothing
    const int dabs = std::max(1, static_cast<int>(std::ceil(distance / step)));
    std::vector<Stroke> strokes;
    for (int i = continuing ? 1 : 0; i <= dabs; ++i) {
        const float t = float(i) / float(dabs);
        strokes.push_back({.axis = s.axis,
                           .center = s.voxel_of({from.x + t * dx, from.y + t * dy}),
                           .radius = ui.brush_radius,
                           .paint = paint});
    }
    engine.paint(strokes, continuing);
    s.last_dab = p;
    ui.unsaved = true;
    mark_all(ui, true, false);
}

void handle_slicer_input(Engine& engine, UiState& ui, SlicerView& s, bool hovered) {
    ImGuiIO& io = ImGui::GetIO();
    const bool left = ImGui::IsMouseDown(ImGuiMouseButton_Left),
               right = ImGui::IsMouseDown(ImGuiMouseButton_Right);
    if (!left && !right) s.last_dab.reset();
    if (!hovered && !s.last_dab) return;
    if (hovered && io.MouseWheel != 0) {
        if (io.KeyCtrl) {
            s.zoom = std::clamp(s.zoom * (io.MouseWheel > 0 ? 1.15f : 1 / 1.15f), 0.5f, 12.0f);
        } else {
            const std::int64_t n[3] = {engine.volume().dims().x, engine.volume().dims().y,
                                       engine.volume().dims().z};
            auto c = ui.cursor;
            c[s.axis] = std::clamp<std::int64_t>(c[s.axis] + (io.MouseWheel > 0 ? 1 : -1), 0,
                                                 n[s.axis] - 1);
            set_cursor(ui, c);
        }
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) && hovered) {
        s.pan.x += io.MouseDelta.x;
        s.pan.y += io.MouseDelta.y;
    }
    if (left || right) {
        const Paint paint = right || ui.tool == Tool::Eraser ? Paint::None : ui.paint;
        paint_drag(engine, ui, s, io.MousePos, paint);
    }
    if (io.KeyShift && hovered)
        if (auto v = s.voxel_at(engine, io.MousePos)) set_cursor(ui, *v);
}

void handle_keys(Engine& engine, UiState& ui) {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    if (ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET))
        ui.brush_radius = std::max(0.5f, ui.brush_radius - 1);
    if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET))
        ui.brush_radius = std::min(40.0f, ui.brush_radius + 1);
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z) && engine.undo()) mark_all(ui, true, false);
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y) && engine.redo()) mark_all(ui, true, false);
}

void materials_panel(std::unique_ptr<Engine>& engine, UiState& ui, const WindowHooks& hooks) {
    section("Materials");
    const auto& mats = engine->materials();
    for (std::size_t i = 0; i < mats.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        MaterialStyle style = mats[i].style;
        bool changed =
            ImGui::ColorEdit3("##colour", style.colour.data(), ImGuiColorEditFlags_NoInputs);
        ImGui::SameLine();
        if (ImGui::RadioButton(style.name.c_str(), ui.shown_material == i)) {
            ui.shown_material = i;
            mark_all(ui, true, true);
        }
        ImGui::SameLine();
        ImGui::TextDisabled(mats[i].frozen ? "frozen" : "live");
        ImGui::SetNextItemWidth(120);
        changed |= ImGui::SliderFloat("opacity", &style.opacity, 0, 1);
        if (changed) {
            engine->set_style(i, style);
            if (hooks.scene_changed) hooks.scene_changed(*engine);
        }
        ImGui::PopID();
    }
    ImGui::SetNextItemWidth(140);
    ImGui::InputText("##name", ui.name_edit, sizeof ui.name_edit);
    ImGui::SameLine();
    if (ImGui::Button("rename live")) {
        MaterialStyle s = engine->live().style;
        s.name = ui.name_edit[0] ? ui.name_edit : s.name;
        engine->set_style(mats.size() - 1, s);
        if (hooks.scene_changed) hooks.scene_changed(*engine);
    }
    if (ImGui::Button("freeze live, add material")) {
        MaterialStyle s{
            .name = ui.name_edit[0] ? ui.name_edit : "material " + std::to_string(mats.size() + 1),
            .colour = {0.95f, 0.85f, 0.6f},
            .opacity = 0.3f};
        engine->add_material(s);
        ui.shown_material = engine->materials().size() - 1;
        mark_all(ui, true, true);
        if (hooks.scene_changed) hooks.scene_changed(*engine);
    }
}

void paint_panel(Engine& engine, UiState& ui) {
    section("Paint");
    int paint = ui.paint == Paint::Material ? 0 : 1;
    ImGui::RadioButton("material", &paint, 0);
    ImGui::SameLine();
    ImGui::RadioButton("not material", &paint, 1);
    ui.paint = paint == 0 ? Paint::Material : Paint::Background;
    int tool = ui.tool == Tool::Brush ? 0 : 1;
    ImGui::RadioButton("brush", &tool, 0);
    ImGui::SameLine();
    ImGui::RadioButton("eraser", &tool, 1);
    ui.tool = tool == 0 ? Tool::Brush : Tool::Eraser;
    ImGui::SliderFloat("size [ ]", &ui.brush_radius, 0.5f, 40.0f, "%.1f voxels");
    if (ImGui::Button("undo (ctrl+z)") && engine.undo()) mark_all(ui, true, false);
    ImGui::SameLine();
    if (ImGui::Button("redo (ctrl+y)") && engine.redo()) mark_all(ui, true, false);
    ImGui::Text("painted: %lld material, %lld not",
                static_cast<long long>(engine.live().paint.count(Paint::Material)),
                static_cast<long long>(engine.live().paint.count(Paint::Background)));
    int view = static_cast<int>(ui.view);
    ImGui::RadioButton("side by side", &view, 0);
    ImGui::SameLine();
    ImGui::RadioButton("overlay", &view, 1);
    ImGui::SameLine();
    ImGui::RadioButton("uncertainty", &view, 2);
    if (view != static_cast<int>(ui.view)) {
        ui.view = static_cast<ClassifiedView>(view);
        mark_all(ui, true, true);
    }
}

void network_panel(Engine& engine, UiState& ui) {
    section("Network");
    FeatureSpec& s = ui.pending_spec;
    if (s.channels == 1) {
        ImGui::Checkbox("gradient", &s.gradient);
        ImGui::SameLine();
    }
    ImGui::Checkbox("position", &s.position);
    int n = s.neighbours == 0 ? 0 : s.neighbours == 6 ? 1 : 2;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    ImGui::Combo("neighbours", &n, "none\0six\0twelve\0");
    s.neighbours = n == 0 ? 0 : n == 1 ? 6 : 12;
    ImGui::SliderInt("hidden", &ui.pending_hidden, 1, 32);
    const bool differs = !(s == engine.spec()) || ui.pending_hidden != engine.options().hidden;
    ImGui::BeginDisabled(!differs);
    if (ImGui::Button("apply (retrains live material)")) {
        try {
            engine.set_spec(s);
            engine.set_hidden(ui.pending_hidden);
            mark_all(ui, false, true);
        } catch (const std::exception& e) {
            ui.message = e.what();
            ui.pending_spec = engine.spec();
        }
    }
    ImGui::EndDisabled();
    ImGui::Text("%d inputs: %s", engine.spec().input_count(),
                format_feature_spec(engine.spec()).c_str());
}

void training_panel(Engine& engine, const WindowHooks& hooks, double iterations_per_second) {
    section("Training");
    bool on = engine.training();
    if (ImGui::Checkbox("train continuously", &on))
        on ? engine.start_training() : engine.pause_training();
    const TrainingStatus st = engine.status();
    ImGui::Text("samples %zu   steps %lld", st.samples, static_cast<long long>(st.steps));
    ImGui::Text("loss %.4f   %.0f steps/s", st.batch_loss, iterations_per_second);
    ImGui::Text("weight version %llu", static_cast<unsigned long long>(engine.version()));
    if (!st.cannot_train_reason.empty())
        ImGui::TextWrapped("waiting: %s", st.cannot_train_reason.c_str());
    section("Server");
    ImGui::TextWrapped("%s", hooks.server_status ? hooks.server_status().c_str() : "not serving");
}

void file_panel(std::unique_ptr<Engine>& engine, UiState& ui, const WindowOptions& options) {
    section("Session");
    if (ImGui::Button("save")) save(*engine, ui, options);
    ImGui::SameLine();
    if (ImGui::Button("load")) {
        try {
            engine = Engine::restore(engine->shared_volume(), load_session(options.session_path));
            ui.message = "loaded " + options.session_path;
            mark_all(ui, true, true);
        } catch (const std::exception& e) {
            ui.message = e.what();
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("export")) {
        // Beside the session: probability and labels as NIfTI on the volume's grid, slice PNGs.
        const std::string stem =
            std::filesystem::path(options.session_path).replace_extension().string();
        try {
            export_probabilities(*engine, stem + "-probability.nii.gz");
            export_labels(*engine, stem + "-labels.nii.gz");
            export_slices(*engine, stem + "-slices");
            ui.message = "exported " + stem + "-probability.nii.gz, -labels.nii.gz, -slices/";
        } catch (const std::exception& e) {
            ui.message = e.what();
        }
    }
    ImGui::TextWrapped("%s%s", options.session_path.c_str(), ui.unsaved ? " (unsaved)" : "");
    if (!ui.message.empty()) ImGui::TextWrapped("%s", ui.message.c_str());
}

// A slider per slicer, beside the wheel, for jumping through the volume.
void slice_sliders(const Engine& engine, UiState& ui) {
    section("Slices");
    static constexpr const char* kLabels[] = {"x (sagittal)", "y (coronal)", "z (axial)"};
    const Dims d = engine.volume().dims();
    const std::int64_t n[3] = {d.x, d.y, d.z};
    for (int a = 0; a < 3; ++a) {
        int index = static_cast<int>(ui.cursor[a]);
        if (ImGui::SliderInt(kLabels[a], &index, 0, static_cast<int>(n[a] - 1))) {
            auto c = ui.cursor;
            c[a] = index;
            set_cursor(ui, c);
        }
    }
}

// For GUI tests driving the mouse: where each slicer drew its slice, in window pixels.
void print_layout(UiState& ui, const Engine& engine) {
    for (const auto& s : ui.slicers) {
        ImVec2& printed = ui.printed_layout[s.axis];
        if (printed.x == s.image_min.x && printed.y == s.image_min.y) continue;
        printed = s.image_min;
        const auto [w, h] = s.extent(engine);
        std::printf("layout slicer %d slice %lld image %.1f %.1f %.1f %.1f voxels %lld %lld\n",
                    s.axis, static_cast<long long>(s.index), s.image_min.x, s.image_min.y,
                    s.image_max.x, s.image_max.y, static_cast<long long>(w),
                    static_cast<long long>(h));
        std::fflush(stdout);
    }
}

void write_screenshot(const std::string& path, int w, int h) {
    std::vector<std::uint8_t> rgb(std::size_t(w) * h * 3), flipped(rgb.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    for (int y = 0; y < h; ++y)
        std::copy_n(&rgb[std::size_t(h - 1 - y) * w * 3], w * 3, &flipped[std::size_t(y) * w * 3]);
    write_png_rgb(path, w, h, flipped);
}

// What the frame log records per frame: the whole frame, the three slicers (texture refresh,
// painting), and ImGui's draw with the buffer swap.
struct FrameTimes {
    double total, slicers, draw;
};

double milliseconds(Clock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
}

}  // namespace

void run_trainer_window(std::unique_ptr<Engine>& engine, const WindowOptions& options,
                        const WindowHooks& hooks) {
    GlfwSession glfw;
    Window window(options.width, options.height, "volpaint trainer");
    ImGuiSession imgui(window.handle);
    UiState ui;
    const Dims d = engine->volume().dims();
    for (int a = 0; a < 3; ++a) ui.slicers[a].axis = a;
    set_cursor(ui, {d.x / 2, d.y / 2, d.z / 2});
    ui.pending_spec = engine->spec();
    ui.pending_hidden = engine->options().hidden;
    engine->start_training();

    std::vector<FrameTimes> frames;
    const auto start = Clock::now();
    bool classified_stale = false;
    auto last_classified = start;
    auto last = start;
    std::int64_t last_steps = 0;
    double steps_per_second = 0;
    auto rate_clock = start;
    while (!glfwWindowShouldClose(window.handle)) {
        glfwPollEvents();
        if (engine->refresh_weights()) {
            classified_stale = true;
            if (hooks.weights_changed)
                hooks.weights_changed(*engine);  // renderers get every version
        }
        // Redrawing the classified slices ten times a second looks live and leaves the frame
        // budget to painting; weights arrive up to fifty times a second.
        if (classified_stale && Clock::now() - last_classified >= std::chrono::milliseconds(100)) {
            mark_all(ui, ui.view == ClassifiedView::Overlay, true);
            classified_stale = false;
            last_classified = Clock::now();
        }
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        handle_keys(*engine, ui);

        const ImVec2 screen = ImGui::GetIO().DisplaySize;
        constexpr float kPanel = 330;
        ImGui::SetNextWindowPos({0, 0});
        ImGui::SetNextWindowSize({kPanel, screen.y});
        ImGui::Begin(
            "controls", nullptr,
            ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
        ImGui::Text("volpaint trainer  %.0f fps", ImGui::GetIO().Framerate);
        materials_panel(engine, ui, hooks);
        paint_panel(*engine, ui);
        slice_sliders(*engine, ui);
        network_panel(*engine, ui);
        training_panel(*engine, hooks, steps_per_second);
        file_panel(engine, ui, options);
        ImGui::End();

        ImGui::SetNextWindowPos({kPanel, 0});
        ImGui::SetNextWindowSize({screen.x - kPanel, screen.y});
        ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {2, 2});
        ImGui::Begin("slicers", nullptr,
                     ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                         ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoScrollbar |
                         ImGuiWindowFlags_NoScrollWithMouse);
        const ImVec2 box{screen.x - kPanel - 8, (screen.y - 12) / 3};
        const auto slicers_start = Clock::now();
        for (auto& s : ui.slicers) {
            ImGui::PushID(s.axis);
            s.refresh_textures(*engine, ui.shown_material, ui.view);
            const bool hovered = s.draw(*engine, box, ui.view, ui.cursor);
            handle_slicer_input(*engine, ui, s, hovered);
            ImGui::PopID();
        }
        ImGui::End();
        ImGui::PopStyleVar();
        if (options.print_layout) print_layout(ui, *engine);

        const auto draw_start = Clock::now();
        ImGui::Render();
        int fw, fh;
        glfwGetFramebufferSize(window.handle, &fw, &fh);
        glViewport(0, 0, fw, fh);
        glClearColor(0.08f, 0.08f, 0.09f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        const auto now = Clock::now();
        const double elapsed = std::chrono::duration<double>(now - start).count();
        const bool exiting =
            options.exit_after_seconds > 0 && elapsed >= options.exit_after_seconds;
        if (exiting && !options.screenshot_path.empty())
            write_screenshot(options.screenshot_path, fw, fh);
        glfwSwapBuffers(window.handle);
        frames.push_back({milliseconds(now - last), milliseconds(draw_start - slicers_start),
                          milliseconds(Clock::now() - draw_start)});
        last = now;
        if (std::chrono::duration<double>(now - rate_clock).count() >= 1.0) {
            const std::int64_t steps = engine->status().steps;
            steps_per_second = double(steps - last_steps) /
                               std::chrono::duration<double>(now - rate_clock).count();
            last_steps = steps;
            rate_clock = now;
        }
        if (ui.unsaved && options.autosave_seconds > 0 &&
            std::chrono::duration<double>(now - ui.last_save).count() >= options.autosave_seconds)
            save(*engine, ui, options);
        if (exiting) break;
    }
    engine->pause_training();
    engine->refresh_weights();
    if (ui.unsaved || !std::filesystem::exists(options.session_path)) save(*engine, ui, options);
    if (!options.frame_log_path.empty()) {
        std::ofstream log(options.frame_log_path);
        for (const FrameTimes& f : frames)
            log << f.total << ' ' << f.slicers << ' ' << f.draw << '\n';
    }
}

}  // namespace volpaint
