#include "trainer/window/trainer_app.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/features/feature_spec_text.h"
#include "common/features/features.h"
#include "common/session/session.h"
#include "common/volume/orientation.h"
#include "trainer/batch/exports.h"
#include "trainer/batch/mask_strokes.h"
#include "trainer/batch/output_names.h"
#include "trainer/engine/engine.h"
#include "trainer/window/help_overlay.h"
#include "trainer/window/job_progress_window.h"
#include "trainer/window/message_footer.h"
#include "trainer/window/slicer_layout.h"
#include "trainer/window/volume_pane.h"
#include "trainer/window/voxel_readout.h"

namespace volpaint {

namespace {

// A size that follows the text (and so the UI scale): n times the font's height.
float em(float n) {
    return n * ImGui::GetFontSize();
}

// A panel section the user can fold away, so a short window shows what matters to them.
// Returns whether it is open.
bool section(const char* title) {
    ImGui::Spacing();
    return ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen);
}

// Where the probability becomes opaque: a surface at `threshold` (the network's 0.5 by default)
// sharpened to `width`, or the paper's linear mapping. True when the user changed it.
bool ramp_controls(OpacityRamp& ramp) {
    bool linear = ramp.is_linear();
    ImGui::SameLine();  // beside the opacity slider; the ramp's own row below
    bool changed = ImGui::Checkbox("linear", &linear);
    if (changed) ramp = linear ? OpacityRamp::linear() : OpacityRamp{};
    if (linear) return changed;
    float threshold = 0.5f * (ramp.lo + ramp.hi), width = ramp.hi - ramp.lo;
    ImGui::SetNextItemWidth(em(6.5f));
    bool moved = ImGui::SliderFloat("surface", &threshold, 0.05f, 0.95f, "%.2f");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(em(5.5f));
    moved |= ImGui::SliderFloat("width", &width, OpacityRamp::kMinWidth, 0.5f, "%.2f");
    if (moved) {  // kept inside [0, 1]: a wide ramp near an end is narrowed, not refused
        width = std::min(width, 2.0f * std::min(threshold, 1.0f - threshold));
        ramp = OpacityRamp::around(threshold, std::max(width, OpacityRamp::kMinWidth));
    }
    return changed || moved;
}

double milliseconds(std::chrono::steady_clock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
}

}  // namespace

TrainerApp::TrainerApp(std::unique_ptr<Engine> engine, WindowOptions options)
    : options_(std::move(options)),
      serve_(options_.serve),
      engine_(std::move(engine)),
      window_(options_.width, options_.height, options_.ui_scale),
      probes_(options_.probes),
      volume_pane_(std::make_unique<VolumePane>(options_.volume_pane)),
      recent_(options_.recent_file.empty() ? RecentVolumes::default_file()
                                           : std::filesystem::path(options_.recent_file)) {
    pending_spec_ = engine_->spec();
    pending_hidden_ = engine_->options().hidden;
    planes_ = std::make_unique<PlaneLoader>(engine_->voxels());
    reset_grey_window();
    if (!recent_.load_error().empty()) std::fprintf(stderr, "%s\n", recent_.load_error().c_str());
    present_volume(options_.view);
    if (options_.serve_at_start) serve_or_throw();
    std::printf("ui scale %.2f\n", double(window_.ui_scale()));
}

TrainerApp::~TrainerApp() = default;

// Each slicer shows one anatomical plane, turned by the volume's voxel-to-world matrix.
void TrainerApp::orient_slicers() {
    const AxisCodes codes = axis_codes(
        voxel_to_world(engine_->voxels().overview().orientation, engine_->voxels().spacing()));
    for (int p = 0; p < 3; ++p) {
        SlicerView& s = slicers_[std::size_t(p)];
        s.plane = static_cast<Plane>(p);
        s.frame = slice_frame(codes, s.plane, options_.convention);
        s.axis = s.frame.normal;
    }
}

void TrainerApp::reset_grey_window() {
    const auto [lo, hi] = engine_->display_range();
    grey_window_ = {lo, hi};
    mark_all(true, false);
}

void TrainerApp::run() {
    engine_->start_training();
    const auto start = Clock::now();
    probes_.start(start);
    last_frame_ = last_classified_ = rate_clock_ = start;
    saved_view_ = view_state();
    while (window_.poll_events())
        if (frame()) break;
    finish();
}

bool TrainerApp::frame() {
    take_new_weights();
    poll_job();
    open_dropped();
    window_.new_frame();
    handle_keys();
    const ImVec2 screen = ImGui::GetIO().DisplaySize;
    const float top = menu_bar();
    const float panel = panel_width(screen), footer = message_footer_height();
    controls_window({0, top}, {panel, screen.y - top - footer});
    draw_message_footer(message_, {0, screen.y - footer}, panel);
    conversion_offer();
    probes_.print_message(message_);
    const auto slicers_start = Clock::now();
    const float pane = volume_pane_->width(screen);  // 0 while it is off
    slicers_window({panel, top}, {screen.x - panel - pane, screen.y - top});
    volume_pane_->draw(*engine_, screen, top);
    if (job_) draw_job_progress(*job_, slicers_min_, slicers_size_);
    draw_help_overlay(help_open_);
    probes_.print_layout(slicers_, *engine_);
    note_view_change();

    const auto draw_start = Clock::now();
    const FramebufferSize size = window_.render();
    const auto now = Clock::now();
    const bool last = probes_.exit_due(now);
    if (last) probes_.write_screenshot(size.width, size.height);
    probes_.job_frame(job_ ? std::optional(job_->progress().fraction) : std::nullopt, size.width,
                      size.height);
    window_.present();
    probes_.slow_down();
    probes_.record_frame({milliseconds(now - last_frame_), milliseconds(draw_start - slicers_start),
                          milliseconds(Clock::now() - draw_start), job_ != nullptr});
    last_frame_ = now;
    update_steps_per_second(now);
    autosave_if_due(now);
    return last;
}

void TrainerApp::take_new_weights() {
    if (engine_->refresh_weights()) {
        classified_stale_ = true;
        volume_pane_->follow();
        serve_.publish(*engine_);  // renderers get every version
    }
    // Redrawing the classified slices ten times a second looks live and leaves the frame budget
    // to painting; weights arrive up to fifty times a second.
    if (classified_stale_ && Clock::now() - last_classified_ >= std::chrono::milliseconds(100)) {
        mark_all(view_ == ClassifiedView::Overlay, true);
        classified_stale_ = false;
        last_classified_ = Clock::now();
    }
}

void TrainerApp::update_steps_per_second(Clock::time_point now) {
    const double seconds = std::chrono::duration<double>(now - rate_clock_).count();
    if (seconds < 1.0) return;
    const std::int64_t steps = engine_->status().steps;
    steps_per_second_ = double(steps - last_steps_) / seconds;
    last_steps_ = steps;
    rate_clock_ = now;
}

// A slice scrolled, a zoom, a pan, the brush, the view mode or the grey window changed since the
// last save: the session is unsaved, so autosave and quitting keep where the user was.
void TrainerApp::note_view_change() {
    if (!unsaved_ && view_state() != saved_view_) unsaved_ = true;
}

void TrainerApp::autosave_if_due(Clock::time_point now) {
    if (unsaved_ && options_.autosave_seconds > 0 &&
        std::chrono::duration<double>(now - last_save_).count() >= options_.autosave_seconds)
        save();
}

void TrainerApp::finish() {
    if (job_) {  // a window closed mid-export: the file being written is left out
        job_->cancel();
        poll_job_until_done();
    }
    engine_->pause_training();
    engine_->refresh_weights();
    if (unsaved_ || !std::filesystem::exists(options_.session_path)) save();
    probes_.write_frame_log();
}

// Wide enough for the longest row of controls at this text size, never more than ~45 % of the
// window, so on a small screen the slicers keep the larger part.
float TrainerApp::panel_width(ImVec2 screen) const {
    return std::min(em(24), std::max(em(17), 0.45f * screen.x));
}

// The panel on the left, top to bottom; it scrolls when the window is too short for it.
void TrainerApp::controls_window(ImVec2 origin, ImVec2 size) {
    ImGui::SetNextWindowPos(origin);
    ImGui::SetNextWindowSize(size);
    ImGui::Begin("controls", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
    // Sliders leave room for their labels: "neighbours" and "opacity" are never clipped.
    ImGui::PushItemWidth(-em(8.5f));
    ImGui::Text("volpaint trainer  %.0f fps", ImGui::GetIO().Framerate);
    materials_panel();
    paint_panel();
    suggestion_panel();
    slice_sliders();
    network_panel();
    training_panel();
    volume_pane_->checkbox();
    session_panel();
    ImGui::PopItemWidth();
    ImGui::End();
}

void TrainerApp::materials_panel() {
    if (!section("Materials")) return;
    const auto& mats = engine_->materials();
    for (std::size_t i = 0; i < mats.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        MaterialStyle style = mats[i].style;
        bool changed =
            ImGui::ColorEdit3("##colour", style.colour.data(), ImGuiColorEditFlags_NoInputs);
        ImGui::SameLine();
        // "show": which classification the slicers show, not what is painted (the Paint panel).
        if (ImGui::RadioButton(("show " + style.name).c_str(), shown_material_ == i)) {
            shown_material_ = i;
            mark_all(true, true);
        }
        ImGui::SameLine();
        ImGui::TextDisabled(mats[i].frozen ? "frozen" : "live");
        ImGui::SetNextItemWidth(em(8));
        changed |= ImGui::SliderFloat("opacity", &style.opacity, 0, 1);
        changed |= ramp_controls(style.ramp);
        if (changed) {
            engine_->set_style(i, style);
            unsaved_ = true;
            scene_changed();
        }
        ImGui::PopID();
    }
    ImGui::SetNextItemWidth(em(9.5f));
    // The name for "rename live" and for the material "freeze live, add material" starts.
    ImGui::InputTextWithHint("##name", "name (rename / new)", name_edit_, sizeof name_edit_);
    ImGui::SameLine();
    if (ImGui::Button("rename live")) {
        MaterialStyle s = engine_->live().style;
        s.name = name_edit_[0] ? name_edit_ : s.name;
        engine_->set_style(mats.size() - 1, s);
        unsaved_ = true;
        scene_changed();
    }
    // Past the limit the button stays, disabled, and says why on hover and in the footer.
    const std::string cannot_add = engine_->cannot_add_material();
    ImGui::BeginDisabled(!cannot_add.empty());
    const bool add = ImGui::Button("freeze live, add material");
    ImGui::EndDisabled();
    const ImVec2 add_lo = ImGui::GetItemRectMin(), add_hi = ImGui::GetItemRectMax();
    probes_.print_widget("add_material",
                         {0.5f * (add_lo.x + add_hi.x), 0.5f * (add_lo.y + add_hi.y)});
    if (!cannot_add.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip("%s", cannot_add.c_str());
        message_ = "cannot add a material: " + cannot_add;
    }
    if (add) {
        MaterialStyle s{
            .name = name_edit_[0] ? name_edit_ : "material " + std::to_string(mats.size() + 1),
            .colour = next_material_colour(engine_->colours()),
            .opacity = 0.3f,
            .ramp = {}};
        engine_->add_material(s);
        forget_suggestions();
        shown_material_ = engine_->materials().size() - 1;
        unsaved_ = true;
        mark_all(true, true);
        scene_changed();
    }
}

void TrainerApp::paint_panel() {
    const bool open = section("Paint");
    const ImVec2 top = ImGui::GetItemRectMin();  // the header: a test checks it never moves
    probes_.print_widget("paint_header", top);
    if (!open) return;
    int paint = paint_ == Paint::Material ? 0 : 1;
    ImGui::RadioButton("material", &paint, 0);
    ImGui::SameLine();
    ImGui::RadioButton("not material", &paint, 1);
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    probes_.print_widget("not_material", {0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)});
    paint_ = paint == 0 ? Paint::Material : Paint::Background;
    int tool = tool_ == Tool::Brush ? 0 : 1;
    ImGui::RadioButton("brush", &tool, 0);
    ImGui::SameLine();
    ImGui::RadioButton("eraser", &tool, 1);
    tool_ = tool == 0 ? Tool::Brush : Tool::Eraser;
    ImGui::SliderFloat("size [ ]", &brush_radius_, 0.5f, max_brush(), "%.1f voxels");
    if (ImGui::Button("undo (ctrl+z)") && engine_->undo()) mark_all(true, false);
    ImGui::SameLine();
    if (ImGui::Button("redo (ctrl+y)") && engine_->redo()) mark_all(true, false);
    ImGui::Text("painted: %lld material, %lld not",
                static_cast<long long>(engine_->live().paint.count(Paint::Material)),
                static_cast<long long>(engine_->live().paint.count(Paint::Background)));
    int view = static_cast<int>(view_);
    ImGui::RadioButton("side by side", &view, 0);
    ImGui::SameLine();
    ImGui::RadioButton("overlay", &view, 1);
    ImGui::SameLine();
    ImGui::RadioButton("uncertainty", &view, 2);
    if (view != static_cast<int>(view_)) {
        view_ = static_cast<ClassifiedView>(view);
        mark_all(true, true);
    }
}

// "next" jumps the slicers to the trainer's next suggestion of where to paint (suggestions.h),
// near where the live material could be, ranking again first when its paint changed since the
// last ranking; a zoomed slicer pans to it.
void TrainerApp::suggestion_panel() {
    if (!section("Where to paint next")) return;
    if (ImGui::Button("next")) jump_to_next_suggestion();
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    probes_.print_widget("next_suggestion", {0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)});
    ImGui::SameLine();
    if (shown_suggestion_) {
        const Suggestion& s = *shown_suggestion_;
        static constexpr const char* kAxes[] = {"x", "y", "z"};
        ImGui::Text("%zu of %zu: %s slice %lld, at %lld %lld %lld", next_suggestion_,
                    suggestions_.size(), kAxes[s.axis], static_cast<long long>(s.voxel[s.axis]),
                    static_cast<long long>(s.voxel[0]), static_cast<long long>(s.voxel[1]),
                    static_cast<long long>(s.voxel[2]));
    } else {
        ImGui::TextDisabled("unsure, disputed, near the material");
    }
}

void TrainerApp::jump_to_next_suggestion() {
    const auto refuse = [this](const char* why) {  // on stdout too, for scripts and the terminal
        message_ = why;
        shown_suggestion_.reset();
        std::printf("suggestion: none, %s\n", why);
        std::fflush(stdout);
    };
    // Without material paint nothing says where the material is: any spot would be arbitrary.
    if (engine_->live().paint.count(Paint::Material) == 0)
        return refuse("paint some material first: suggestions lie near it");
    if (!engine_->live().weights)
        return refuse("no suggestions before the live material has weights");
    // The second opinion trains on, and the ranking reads, the whole classified volume.
    if (!engine_->voxels().held())
        return refuse("no suggestions on a volume read in pieces: they rank the whole volume");
    const std::size_t strokes = engine_->live().strokes().size();
    if (suggestions_.empty() || next_suggestion_ >= suggestions_.size() ||
        suggested_for_strokes_ != strokes) {
        if (!suggester_) suggester_.emplace(*engine_);
        suggestions_ = suggester_->suggest(*engine_);  // blocks a fraction of a second
        suggested_for_strokes_ = strokes;
        next_suggestion_ = 0;
    }
    if (suggestions_.empty()) return refuse("nothing unsure near the material");
    shown_suggestion_ = suggestions_[next_suggestion_++];
    set_cursor(shown_suggestion_->voxel);
    for (SlicerView& s : slicers_) s.bring_into_view(*engine_, shown_suggestion_->voxel);
    const auto& v = shown_suggestion_->voxel;  // also on stdout, for scripts and the terminal
    std::printf("suggestion %zu of %zu: axis %d, voxel %lld %lld %lld\n", next_suggestion_,
                suggestions_.size(), shown_suggestion_->axis, static_cast<long long>(v[0]),
                static_cast<long long>(v[1]), static_cast<long long>(v[2]));
    std::fflush(stdout);
}

// A slider per slicer, beside the wheel, for jumping through the volume.
void TrainerApp::slice_sliders() {
    if (!section("Slices")) return;
    static constexpr const char* kPlanes[] = {"sagittal", "coronal", "axial"};
    const Dims d = engine_->dims();
    const std::int64_t n[3] = {d.x, d.y, d.z};
    for (int a = 0; a < 3; ++a) {
        int index = static_cast<int>(cursor_[a]);
        int plane = 0;  // the plane of the slicer that slices along voxel axis a
        for (const SlicerView& s : slicers_)
            if (s.axis == a) plane = static_cast<int>(s.plane);
        char label[32];
        std::snprintf(label, sizeof label, "%c (%s)", "xyz"[a], kPlanes[plane]);
        if (ImGui::SliderInt(label, &index, 0, static_cast<int>(n[a] - 1))) {
            auto c = cursor_;
            c[a] = index;
            set_cursor(c);
        }
    }
    grey_window_controls();
}

// Window and level of the grey slices (display only), also Alt + drag on a slicer.
void TrainerApp::grey_window_controls() {
    const auto [min, max] = engine_->voxels().overview().value_range();
    float level = grey_window_.level(), width = grey_window_.width();
    const float range = std::max(max - min, 1e-6f);
    ImGui::SetNextItemWidth(em(5.5f));
    bool moved = ImGui::SliderFloat("level", &level, min, max, "%.4g");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(em(5.5f));
    moved |= ImGui::SliderFloat("window", &width, range / 1000, 2 * range, "%.4g");
    ImGui::SameLine();
    if (ImGui::Button("auto")) reset_grey_window();
    if (moved) {
        grey_window_ = DisplayWindow::from_level_width(level, std::max(width, range / 1000));
        mark_all(true, false);
    }
}

void TrainerApp::network_panel() {
    if (!section("Network")) return;
    FeatureSpec& s = pending_spec_;
    if (s.channels == 1) {
        ImGui::Checkbox("gradient", &s.gradient);
        ImGui::SameLine();
    }
    ImGui::Checkbox("position", &s.position);
    int n = s.neighbours == 0 ? 0 : s.neighbours == 6 ? 1 : 2;
    ImGui::Combo("neighbours", &n, "none\0six\0twelve\0");
    s.neighbours = n == 0 ? 0 : n == 1 ? 6 : 12;
    // sin/cos of x, y, z at 1, 2, 4, ... cycles across the volume: sharper position-defined
    // boundaries (deep structures), at some cost in the shader.
    ImGui::SliderInt("position octaves", &s.position_frequencies, 0,
                     FeatureSpec::kMaxPositionFrequencies);
    ImGui::SliderInt("hidden", &pending_hidden_, 1, 32);
    const bool differs = !(s == engine_->spec()) || pending_hidden_ != engine_->options().hidden;
    ImGui::BeginDisabled(!differs);
    if (ImGui::Button("apply (retrains live material)")) {
        try {
            engine_->set_spec(s);
            engine_->set_hidden(pending_hidden_);
            forget_suggestions();
            mark_all(false, true);
        } catch (const std::exception& e) {
            message_ = e.what();
            pending_spec_ = engine_->spec();
        }
    }
    ImGui::EndDisabled();
    ImGui::TextWrapped("%d inputs: %s", engine_->spec().input_count(),
                       format_feature_spec(engine_->spec()).c_str());
}

void TrainerApp::training_panel() {
    if (section("Training")) training_status();
    if (section("Server")) server_panel();
}

void TrainerApp::training_status() {
    bool on = engine_->training();
    if (ImGui::Checkbox("train continuously", &on))
        on ? engine_->start_training() : engine_->pause_training();
    bool prior = engine_->background_prior();
    if (ImGui::Checkbox("far values are not material", &prior)) {
        engine_->set_background_prior(prior);
        unsaved_ = true;
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "voxels all over the volume whose value lies far from every value painted as this\n"
            "material train as not material, so what no stroke reaches (air, the other side\n"
            "of the head) is decided by its value, not by where it is");
    const TrainingStatus st = engine_->status();
    ImGui::Text("samples %zu (%zu from far values)   steps %lld", st.samples,
                engine_->prior_samples(), static_cast<long long>(st.steps));
    ImGui::Text("loss %.4f   %.0f steps/s", st.batch_loss, steps_per_second_);
    ImGui::Text("weight version %llu", static_cast<unsigned long long>(engine_->version()));
    if (!st.cannot_train_reason.empty())
        ImGui::TextWrapped("waiting: %s", st.cannot_train_reason.c_str());
}

void TrainerApp::session_panel() {
    if (!section("Session")) return;
    if (ImGui::Button("save")) save();
    ImGui::SameLine();
    if (ImGui::Button("save as...")) save_session_as();
    ImGui::SameLine();
    // "revert": what it does is go back to the session last saved (or autosaved).
    if (ImGui::Button("revert to saved")) load();
    ImGui::BeginDisabled(job_ != nullptr);
    if (ImGui::Button("export (ctrl+e)")) export_results();
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("open volume... (ctrl+o)") && !job_) choose_and_open(false);
    ImGui::TextWrapped("%s%s", options_.session_path.c_str(), unsaved_ ? " (unsaved)" : "");
    mask_import();
}

// A previous segmentation or an atlas region (MASK or LABELS:value) as the live material's
// paint, one action (undo takes it back), as --paint-from does.
void TrainerApp::mask_import() {
    ImGui::SetNextItemWidth(em(11.5f));
    ImGui::InputTextWithHint("##mask", "mask.nii.gz[:label]", mask_path_.data(), mask_path_.size());
    ImGui::SameLine();
    if (!ImGui::Button("paint from mask")) return;
    try {
        engine_->paint(strokes_from_mask_file(mask_path_.data(), engine_->dims(), LoadOptions{}),
                       false);
        message_ = std::string("painted from ") + mask_path_.data();
        unsaved_ = true;
        mark_all(true, false);
    } catch (const std::exception& e) {  // a missing file, another grid, an empty region
        message_ = e.what();
    }
}

// The slicers right of the panel (three, or one for a single slice), in the grid that shows them
// largest (slicer_layout.h).
void TrainerApp::slicers_window(ImVec2 origin, ImVec2 area) {
    slicers_min_ = origin;
    slicers_size_ = area;
    ImGui::SetNextWindowPos(origin);
    ImGui::SetNextWindowSize(area);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {2, 2});
    // No background of its own: the frame's clear is it, and on a software rasteriser at
    // 2560 x 1440 every full-window fill costs several milliseconds.
    ImGui::Begin("slicers", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                     ImGuiWindowFlags_NoBackground);
    const float readout = ImGui::GetTextLineHeightWithSpacing();  // the line along the foot
    const ImVec2 inner{area.x - 8, area.y - 8 - readout};
    const std::array<bool, 3> shown = slicers_to_show(engine_->dims());
    const int count = static_cast<int>(std::count(shown.begin(), shown.end(), true));
    const SlicerGrid grid =
        choose_slicer_grid(inner, count, view_ == ClassifiedView::Overlay ? 1.1f : 2.2f);
    std::optional<std::array<std::int64_t, 3>> under_cursor;
    const SlicePlane* hovered_plane = nullptr;
    int cell = 0;
    for (SlicerView& s : slicers_) {
        s.shown = shown[std::size_t(s.axis)];
        if (!s.shown) continue;
        ImGui::PushID(s.axis);
        const int column = cell % grid.columns, row = cell / grid.columns;
        ++cell;
        ImGui::SetCursorScreenPos(
            {origin.x + 4 + float(column) * grid.cell.x, origin.y + 4 + float(row) * grid.cell.y});
        SlicePlane plane =
            planes_->plane(s.axis, s.axis, s.index, voxel_reach(engine_->spec().inputs()));
        if (plane.full_resolution()) plane.stride = s.stride_for(*engine_);
        s.show_plane(std::move(plane));
        s.refresh_textures(*engine_, shown_material_, view_, {grey_window_.lo, grey_window_.hi},
                           classifier_);
        std::optional<std::array<std::int64_t, 3>> marker;
        if (shown_suggestion_) marker = shown_suggestion_->voxel;
        const bool hovered =
            s.draw(*engine_, {grid.cell.x - 4, grid.cell.y - 4}, view_, cursor_, marker);
        if (hovered) {
            under_cursor = s.voxel_at(*engine_, ImGui::GetIO().MousePos);
            hovered_plane = &s.shown_plane;
        }
        handle_slicer_input(s, hovered);
        ImGui::PopID();
    }
    if (const std::string why = planes_->take_error(); !why.empty()) message_ = why;
    if (under_cursor) {  // what is under the cursor, along the window's foot
        const std::string line = voxel_readout(*engine_, *under_cursor, hovered_plane);
        ImGui::GetWindowDrawList()->AddText({origin.x + 6, origin.y + area.y - readout},
                                            IM_COL32(240, 240, 200, 255), line.c_str());
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

// The brush never exceeds what the engine accepts (max_stroke_radius, strokes.h): on a small
// volume the slider stops at its largest extent.
float TrainerApp::max_brush() const {
    return std::min(40.0f, static_cast<float>(max_stroke_radius(engine_->dims())));
}

void TrainerApp::handle_keys() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    handle_file_keys();
    if (ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET))
        brush_radius_ = std::max(0.5f, brush_radius_ - 1);
    if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET))
        brush_radius_ = std::min(max_brush(), brush_radius_ + 1);
    // No key repeat: a held key would open and close it again.
    const bool question = io.KeyShift && ImGui::IsKeyPressed(GLFW_KEY_SLASH, false);
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false) || question) help_open_ = !help_open_;
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) help_open_ = false;
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z) && engine_->undo()) mark_all(true, false);
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y) && engine_->redo()) mark_all(true, false);
}

void TrainerApp::handle_slicer_input(SlicerView& s, bool hovered) {
    ImGuiIO& io = ImGui::GetIO();
    const bool left = ImGui::IsMouseDown(ImGuiMouseButton_Left),
               right = ImGui::IsMouseDown(ImGuiMouseButton_Right);
    if (!left && !right) s.last_dab.reset();
    if (!hovered && !s.last_dab) return;
    if (hovered && io.MouseWheel != 0) {
        // Every click of the wheel counts, however many one slow frame collected; a touchpad's
        // fraction of a click still moves one.
        const long clicks = io.MouseWheel > 0 ? std::max(1L, std::lround(io.MouseWheel))
                                              : std::min(-1L, std::lround(io.MouseWheel));
        if (io.KeyCtrl) {
            s.set_pose(s.zoom * std::pow(1.15f, float(clicks)), s.pan);
        } else {
            const Dims d = engine_->dims();
            const std::int64_t n[3] = {d.x, d.y, d.z};
            auto c = cursor_;
            c[s.axis] = std::clamp<std::int64_t>(c[s.axis] + clicks, 0, n[s.axis] - 1);
            set_cursor(c);
        }
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) && hovered) {
        s.set_pose(s.zoom, {s.pan.x + io.MouseDelta.x, s.pan.y + io.MouseDelta.y});
    }
    if (io.KeyAlt && left) {  // window and level, as the radiology viewers' drag: no paint
        const auto [min, max] = engine_->voxels().overview().value_range();
        grey_window_ = dragged(grey_window_, io.MouseDelta.x, io.MouseDelta.y, max - min);
        mark_all(true, false);
        return;
    }
    if (left || right) paint_frame_path(s, right || tool_ == Tool::Eraser ? Paint::None : paint_);
    if (io.KeyShift && hovered)
        if (auto v = s.voxel_at(*engine_, io.MousePos)) set_cursor(*v);
    if (hovered) draw_brush_outline(s, io.MousePos);
}

// The brush as a circle under the cursor, its radius in the slicer's own voxels.
void TrainerApp::draw_brush_outline(const SlicerView& s, ImVec2 mouse) const {
    const ImVec2 p = s.plane_at(*engine_, mouse);
    const ImVec2 edge = s.screen_at(*engine_, {p.x + brush_radius_, p.y});
    const float r = std::hypot(edge.x - mouse.x, edge.y - mouse.y);
    // In the live material's colour, as its paint is drawn: solid for material, dashed for "not
    // material" (the paint's hatching); white for the eraser.
    const auto& c = engine_->live().style.colour;
    const ImU32 colour = tool_ == Tool::Eraser
                             ? IM_COL32(255, 255, 255, 200)
                             : ImGui::ColorConvertFloat4ToU32({c[0], c[1], c[2], 0.9f});
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    if (tool_ == Tool::Eraser || paint_ == Paint::Material) {
        dl->AddCircle(mouse, std::max(r, 2.0f), colour, 32, 1.5f);
        return;
    }
    constexpr int kDashes = 12;
    constexpr float kStep = 2.0f * 3.14159265f / kDashes;
    for (int i = 0; i < kDashes; ++i) {
        dl->PathArcTo(mouse, std::max(r, 2.0f), i * kStep, (i + 0.6f) * kStep, 4);
        dl->PathStroke(colour, 0, 1.5f);
    }
}

// A drag paints through every cursor position of the frame in order (a slow frame holds many),
// so its path is the mouse's, not a straight line from the last frame's position.
void TrainerApp::paint_frame_path(SlicerView& s, Paint paint) {
    const auto& path = window_.cursor_path();
    if (path.empty() || !s.last_dab) {
        paint_drag(s, ImGui::GetIO().MousePos, paint);
        return;
    }
    for (const CursorSample& at : path) paint_drag(s, {at.x, at.y}, paint);
}

// Paints dabs from the last drag position to this one, so a fast stroke leaves no gaps; a drag is
// one action for undo.
void TrainerApp::paint_drag(SlicerView& s, ImVec2 screen, Paint paint) {
    const ImVec2 p = s.plane_at(*engine_, screen);
    const bool continuing = s.last_dab.has_value();
    if (!continuing && !s.voxel_at(*engine_, screen)) {  // a press beside the image paints nothing
        message_ = "outside the slice: nothing painted (press on the image)";
        return;
    }
    const ImVec2 from = s.last_dab.value_or(p);
    const float dx = p.x - from.x, dy = p.y - from.y;
    const float step = std::max(0.5f, brush_radius_ * 0.5f);
    const float distance = std::sqrt(dx * dx + dy * dy);
    if (continuing && distance < step) return;  // a held, resting mouse adds nothing
    const int dabs = std::max(1, static_cast<int>(std::ceil(distance / step)));
    std::vector<Stroke> strokes;
    for (int i = continuing ? 1 : 0; i <= dabs; ++i) {
        const float t = float(i) / float(dabs);
        strokes.push_back({.axis = s.axis,
                           .center = s.voxel_of({from.x + t * dx, from.y + t * dy}),
                           .radius = brush_radius_,
                           .paint = paint});
    }
    try {
        engine_->paint(strokes, continuing);
    } catch (const std::invalid_argument& e) {  // a stroke the engine refuses: say why, paint none
        message_ = e.what();
        return;
    }
    s.last_dab = p;
    unsaved_ = true;
    mark_all(true, false);
}

void TrainerApp::mark_all(bool paint, bool classified) {
    for (SlicerView& s : slicers_) {
        s.paint_dirty |= paint;
        s.classified_dirty |= classified;
    }
}

void TrainerApp::set_cursor(const std::array<std::int64_t, 3>& voxel) {
    cursor_ = voxel;
    for (SlicerView& s : slicers_) {
        if (s.index != voxel[s.axis]) {
            s.index = voxel[s.axis];
            s.paint_dirty = s.classified_dirty = true;
        }
    }
}

void TrainerApp::forget_suggestions() {
    suggester_.reset();
    suggestions_.clear();
    shown_suggestion_.reset();
    next_suggestion_ = 0;
}

void TrainerApp::scene_changed() {
    volume_pane_->follow();
    serve_.update_scene(*engine_);
}

void TrainerApp::save() {
    try {
        Session session = engine_->to_session(options_.volume_path, options_.volume_hash);
        session.view = view_state();
        save_session(options_.session_path, session);
        saved_view_ = *session.view;
        message_ = "saved " + options_.session_path;
        unsaved_ = false;
    } catch (const std::exception& e) {
        message_ = e.what();
    }
    last_save_ = Clock::now();
}

void TrainerApp::load() {
    try {
        const Session session = load_session(options_.session_path);
        try {
            adopt(Engine::restore(engine_->voxels(), session));
        } catch (const SessionError& e) {  // what does not fit this volume, without the file
            throw SessionError(options_.session_path + ": " + e.what());
        }
        message_ = "reverted to the session saved in " + options_.session_path;
    } catch (const std::exception& e) {
        message_ = e.what();  // the engine in use stays
    }
}

// Puts a restored engine in the old one's place as start-up would have set it up: training as
// before, the panel's pending spec and shown material valid for it, renderers told at once.
void TrainerApp::adopt(std::unique_ptr<Engine> engine) {
    const bool was_training = engine_->training();
    forget_suggestions();  // its second network was made for the old engine
    if (&engine->voxels().source() != &engine_->voxels().source())
        planes_ = std::make_unique<PlaneLoader>(engine->voxels());
    engine_ = std::move(engine);
    if (was_training) engine_->start_training();
    pending_spec_ = engine_->spec();
    pending_hidden_ = engine_->options().hidden;
    shown_material_ = std::min(shown_material_, engine_->materials().size() - 1);
    reset_grey_window();
    unsaved_ = false;
    saved_view_ = view_state();
    mark_all(true, true);
    scene_changed();
    serve_.publish(*engine_);
}

}  // namespace volpaint
