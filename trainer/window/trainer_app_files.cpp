// TrainerApp's File menu: opening volumes and sessions (dialog, drag and drop, recent list),
// "save as", and the background jobs that keep the window drawing meanwhile. The rest of the
// app is trainer/window/trainer_app.cpp.
#include <GLFW/glfw3.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "common/base/enum_names.h"
#include "common/session/session.h"
#include "common/volume/open_source.h"
#include "common/volume/pyramid_cache_path.h"
#include "common/volume/volume_hash.h"
#include "common/volume/volume_summary.h"
#include "trainer/batch/convert_to_bdv.h"
#include "trainer/batch/export_files.h"
#include "trainer/batch/exports.h"
#include "trainer/batch/output_names.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/volume_session.h"
#include "trainer/window/file_dialog.h"
#include "trainer/window/trainer_app.h"

namespace volpaint {

namespace {

std::string file_name(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

// A spec carried over from the volume open before, unless the new one has other channels
// (grey after colour, or colour after grey): then that kind's recommended spec.
FeatureSpec spec_for(const FeatureSpec& previous, const Volume& volume) {
    if (previous.channels == volume.channels()) return previous;
    return volume.channels() == 3 ? FeatureSpec::paper_rgb(6) : FeatureSpec::recommended_scalar();
}

// Opening a volume on the worker, its steps on the job's progress bar.
OpenedVolume open_on_worker(const std::string& path, const std::string& named_session,
                            const LoadOptions& load, const FeatureSpec& spec,
                            const TrainingOptions& training, JobProgress& progress) {
    return open_volume_session(
        {.volume_path = path,
         .session_path = named_session,
         .load = load,
         .spec_for = [spec](const Volume& volume) { return spec_for(spec, volume); },
         .training = training},
        [&progress](const std::string& step, double done) { progress.report(step, done); });
}

// The view modes as sessions name them (session_view.h checks the names on load).
constexpr EnumName<ClassifiedView> kViewModes[] = {{ClassifiedView::SideBySide, "side by side"},
                                                   {ClassifiedView::Overlay, "overlay"},
                                                   {ClassifiedView::Uncertainty, "uncertainty"}};

int trained_materials(const ExportSource& source) {
    return static_cast<int>(std::count_if(source.materials.begin(), source.materials.end(),
                                          [](const ExportMaterial& m) { return m.weights; }));
}

// One step per file of an export, so the bar runs once across all of them.
struct ExportSteps {
    JobProgress& job;
    int files;
    int index = -1;
    std::string current;
    void operator()(const std::string& file, double fraction) {
        if (file != current) {
            current = file;
            ++index;
        }
        job.report("writing " + file_name(file), (index + fraction) / files);
    }
};

// A Save chooser starting in the working folder, proposing `name`; it asks before replacing a
// file.
std::optional<std::string> choose_save_path(const std::string& title, const std::string& name,
                                            std::vector<FileFilter> filters) {
    return choose_path({.kind = ChooserKind::Save,
                        .title = title,
                        .folder = std::filesystem::current_path().string(),
                        .suggested_name = name,
                        .filters = std::move(filters),
                        .confirm_overwrite = true});
}

}  // namespace

float TrainerApp::menu_bar() {
    export_overwrite_prompt();
    if (!ImGui::BeginMainMenuBar()) return 0;
    file_menu();
    if (ImGui::BeginMenu("Help")) {
        if (ImGui::MenuItem("Keys and mouse", "F1")) help_open_ = true;
        ImGui::EndMenu();
    }
    const float height = ImGui::GetWindowSize().y;
    ImGui::EndMainMenuBar();
    return height;
}

void TrainerApp::file_menu() {
    if (!ImGui::BeginMenu("File")) return;
    const bool idle = !job_;
    if (ImGui::MenuItem("Open volume...", "Ctrl+O", false, idle)) choose_and_open(false);
    if (ImGui::MenuItem("Open DICOM or TIFF folder...", nullptr, false, idle))
        choose_and_open(true);
    if (ImGui::BeginMenu("Open recent", idle)) {
        const auto recent = recent_.existing();
        if (recent.empty()) ImGui::TextDisabled("none yet");
        for (const std::string& path : recent)
            if (ImGui::MenuItem(path.c_str())) open_volume(path);
        ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Open session...", nullptr, false, idle)) choose_and_open_session();
    ImGui::Separator();
    if (ImGui::MenuItem("Save session", "Ctrl+S")) save();
    if (ImGui::MenuItem("Save session as...", "Ctrl+Shift+S")) save_session_as();
    if (ImGui::MenuItem("Revert to saved")) load();
    ImGui::Separator();
    if (ImGui::MenuItem("Export results...", "Ctrl+E", false, idle)) export_results();
    if (ImGui::MenuItem("Export weights...")) choose_export_weights();
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    probes_.print_widget("export_weights", {0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)});
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) window_.request_close();
    ImGui::EndMenu();
}

void TrainerApp::handle_file_keys() {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || !io.KeyCtrl) return;
    if (ImGui::IsKeyPressed(GLFW_KEY_O, false) && !job_) choose_and_open(false);
    if (ImGui::IsKeyPressed(GLFW_KEY_S, false)) io.KeyShift ? save_session_as() : save();
    if (ImGui::IsKeyPressed(GLFW_KEY_E, false) && !job_) export_results();
    if (ImGui::IsKeyPressed(GLFW_KEY_Q, false)) window_.request_close();
}

// A volume (or a folder of slices) dropped on the window opens; a .vps opens as a session.
void TrainerApp::open_dropped() {
    const auto dropped = window_.take_dropped();
    if (dropped.empty()) return;
    if (dropped.size() > 1)
        message_ = "dropped " + std::to_string(dropped.size()) + " files: opening the first, " +
                   dropped.front();
    const std::string& path = dropped.front();
    if (path.ends_with(".vps"))
        open_session_file(path);
    else
        open_volume(path);
}

void TrainerApp::choose_and_open(bool folder) {
    try {
        const auto folder_now = std::filesystem::path(options_.volume_path).parent_path().string();
        const auto path = choose_path(
            {.kind = folder ? ChooserKind::OpenFolder : ChooserKind::OpenFile,
             .title = folder ? "Open a DICOM series or TIFF stack folder" : "Open a volume",
             .folder = folder_now,
             .suggested_name = "",
             .filters = folder ? std::vector<FileFilter>{} : volume_filters(),
             .confirm_overwrite = true});
        if (path) open_volume(*path);
    } catch (const std::exception& e) {
        message_ = e.what();
    }
}

void TrainerApp::choose_and_open_session() {
    try {
        const auto path = choose_path({.kind = ChooserKind::OpenFile,
                                       .title = "Open a session",
                                       .folder = "",
                                       .suggested_name = "",
                                       .filters = session_filters(),
                                       .confirm_overwrite = true});
        if (path) open_session_file(*path);
    } catch (const std::exception& e) {
        message_ = e.what();
    }
}

// A session names its volume; that volume opens with this session (not its per-volume one).
void TrainerApp::open_session_file(const std::string& path) {
    try {
        open_volume(load_session(path).volume_path, path);
    } catch (const std::exception& e) {  // unreadable, or not a session
        message_ = e.what();
    }
}

// The work so far is saved in the current volume's session first; the new volume is read, hashed
// and its features prepared on a worker, and replaces the current one only once all that worked.
void TrainerApp::open_volume(const std::string& path, const std::string& session_path) {
    if (job_) {
        message_ = "busy (" + job_->title() + "): open " + path + " when it is done";
        return;
    }
    try {
        if (const std::string why = too_big_to_inflate(path, options_.load); !why.empty()) {
            message_ = path + ": " + why;
            conversion_offer_ = path;
            return;
        }
    } catch (const std::exception& e) {  // an unreadable header: said, nothing opened
        message_ = e.what();
        return;
    }
    save();
    const LoadOptions load = options_.load;
    const FeatureSpec spec = engine_->spec();
    const TrainingOptions training = engine_->options();
    start_job("opening " + file_name(path), [=, this](JobProgress& p) -> BackgroundJob::Result {
        auto opened = std::make_shared<OpenedVolume>(
            open_on_worker(path, session_path, load, spec, training, p));
        std::string message = "opened " + path + "; " +
                              (opened->restored ? "restored its session " : "new session ") +
                              opened->session_path;
        return {.message = std::move(message), .on_ui_thread = [this, path, opened] {
                    adopt_volume(std::move(opened->engine), path, opened->hash,
                                 opened->session_path, opened->view);
                }};
    });
}

namespace {
// Beside the input where its folder is writable (BigDataViewer's XML + HDF5, so Fiji opens it
// too), else in the user's cache folder.
std::string converted_path(const std::string& input) {
    const std::string beside = default_bdv_output(input);
    const auto folder = std::filesystem::path(beside).parent_path();
    if (access(folder.empty() ? "." : folder.c_str(), W_OK) == 0) return beside;
    const auto dir = user_pyramid_cache_dir(input).parent_path() / "converted";
    std::filesystem::create_directories(dir);
    return (dir / std::filesystem::path(beside).filename()).string();
}
}  // namespace

void TrainerApp::conversion_offer() {
    if (conversion_offer_.empty()) return;
    ImGui::OpenPopup("Convert to open?");
    if (!ImGui::BeginPopupModal("Convert to open?", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
        return;
    ImGui::TextUnformatted(file_name(conversion_offer_).c_str());
    ImGui::TextWrapped(
        "is a gzip-compressed NIfTI larger than the memory budget: gzip has no random access, so "
        "it cannot be read in pieces. Convert it once to a chunked BigDataViewer file with a "
        "pyramid (%s), then open that?",
        converted_path(conversion_offer_).c_str());
    const bool convert = ImGui::Button("convert and open");
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    probes_.print_widget("convert_and_open", {0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)});
    ImGui::SameLine();
    const bool dismiss = ImGui::Button("not now");
    if (convert || dismiss) {
        const std::string input = std::exchange(conversion_offer_, {});
        ImGui::CloseCurrentPopup();
        if (convert) convert_and_open(input);
    }
    ImGui::EndPopup();
}

// On a worker with the job's bar; a conversion cut off (the window closed) is continued by the
// next one.
void TrainerApp::convert_and_open(const std::string& input) {
    std::string output;
    try {
        output = converted_path(input);
    } catch (const std::exception& e) {
        message_ = e.what();
        return;
    }
    const LoadOptions load = options_.load;
    start_job("converting " + file_name(input), [=, this](JobProgress& p) -> BackgroundJob::Result {
        const BdvConversion done = convert_to_bdv(
            input, output, load, [&p](const std::string& step, double f) { p.report(step, f); });
        return {.message = done.summary,
                .on_ui_thread = [this, xml = done.output] { open_volume(xml); }};
    });
}

void TrainerApp::adopt_volume(std::unique_ptr<Engine> engine, const std::string& path,
                              const std::string& hash, const std::string& session_path,
                              const std::optional<SessionView>& view) {
    options_.volume_path = path;
    options_.volume_hash = hash;
    options_.session_path = session_path;
    adopt(std::move(engine));
    present_volume(view);
    std::printf("%s\n", describe(engine_->voxels()).c_str());
}

// What a volume shown anew starts from, at start-up and after opening one: the slicers oriented
// to it and centred at zoom 1, then the view its session saved, if any; the recent list and the
// window's title name it.
void TrainerApp::present_volume(const std::optional<SessionView>& view) {
    orient_slicers();
    const Dims d = engine_->dims();
    set_cursor({d.x / 2, d.y / 2, d.z / 2});
    for (SlicerView& s : slicers_) {
        s.zoom = 1;
        s.pan = {0, 0};
    }
    if (view) restore_view(*view);
    if (!options_.volume_path.empty() && !recent_.add(options_.volume_path))
        std::fprintf(stderr, "recent volumes: %s\n", recent_.write_error().c_str());
    window_.set_title("volpaint trainer - " + file_name(options_.volume_path));
}

void TrainerApp::save_session_as() {
    try {
        const auto path =
            choose_save_path("Save the session as", volume_stem() + ".vps", session_filters());
        if (!path) return;
        options_.session_path = *path;  // autosaves go there from now on
        save();
    } catch (const std::exception& e) {
        message_ = e.what();
    }
}

void TrainerApp::poll_job_until_done() {
    while (job_) {
        poll_job();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

void TrainerApp::start_job(std::string title, BackgroundJob::Work work) {
    std::printf("%s...\n", title.c_str());
    job_ = std::make_unique<BackgroundJob>(std::move(title), std::move(work));
}

void TrainerApp::poll_job() {
    if (!job_) return;
    std::optional<JobOutcome> outcome = job_->poll();
    if (!outcome) return;
    std::printf("%s (%.1f s)\n", outcome->message.c_str(), job_->seconds());
    job_.reset();
    if (std::exchange(resume_training_after_job_, false)) engine_->start_training();
    message_ = outcome->message;
    if (outcome->on_ui_thread) {
        try {
            outcome->on_ui_thread();
        } catch (const std::exception& e) {
            message_ = e.what();
        }
    }
}

// The volume's name without its extension: what exports are named after by default.
std::string TrainerApp::volume_stem() const {
    const std::string name = split_extension(file_name(options_.volume_path)).first;
    return name.empty() ? std::string("volpaint") : name;
}

// Probability and labels as NIfTI on the volume's grid, slice PNGs: to a folder and base name
// chosen in a Save dialog (first the current folder and the volume's name, then the last
// export's), written on a worker from the weights as they are now.
void TrainerApp::export_results() {
    if (trained_materials(export_source(*engine_)) == 0) {
        message_ = "nothing to export yet: no material has weights (paint both paints first)";
        return;
    }
    const std::filesystem::path last(export_base_);
    try {
        const auto path = choose_path(
            {.kind = ChooserKind::Save,
             .title = "Export results",
             .folder = last.empty() ? std::filesystem::current_path().string()
                                    : last.parent_path().string(),
             .suggested_name = last.empty() ? volume_stem() : last.filename().string(),
             .filters = {},
             .confirm_overwrite = false});  // the name is a base of several files: asked below
        if (path) export_to(export_base(*path), false);
    } catch (const std::exception& e) {
        message_ = e.what();
    }
}

// No silent overwrite: when any of the export's files exist, the prompt asks first. Files of an
// earlier export to the same base that this one no longer writes are removed once it is done.
void TrainerApp::export_to(const std::string& base, bool overwrite) {
    export_base_ = base;
    ExportSource source = export_source(*engine_);
    // The slices on screen are made here (the engine is the UI thread's), written by the job.
    std::vector<NamedImage> slices = slice_images(*engine_, cursor_);
    std::vector<std::string> slice_names;
    for (const NamedImage& n : slices) slice_names.push_back(n.name);
    ExportFiles files = export_files(base, source, slice_names);
    if (!overwrite) {
        auto existing = existing_files(files);
        if (!existing.empty()) {
            export_would_overwrite_ = std::move(existing);
            return;
        }
    }
    const int steps = trained_materials(source) + 1;  // a probability each, then the labels
    // The export's threads run below the UI's priority; training would take the cores from
    // them, so it waits (its weights are already in `source`) and resumes when the job ends.
    if (engine_->training()) {
        engine_->pause_training();
        resume_training_after_job_ = true;
    }
    const std::string name = file_name(base);
    start_job("exporting " + name,
              [source = std::move(source), slices = std::move(slices), files = std::move(files),
               name, steps](JobProgress& p) -> BackgroundJob::Result {
                  p.report("writing " + name + "-slices/", 0);
                  write_slice_images(files.slices_folder, slices);
                  ExportSteps progress{p, steps, -1, {}};
                  export_probabilities(source, files.probability, std::ref(progress));
                  export_labels(source, files.labels, std::ref(progress));
                  const std::size_t removed = remove_stale_files(files);
                  return {.message = "exported " + name +
                                     "-probability.nii.gz, -labels.nii.gz, -slices/ " +
                                     "(the slices shown) in " +
                                     std::filesystem::path(files.labels).parent_path().string() +
                                     (removed ? "; removed " + std::to_string(removed) +
                                                    " file(s) of an earlier export"
                                              : "")};
              });
}

void TrainerApp::export_overwrite_prompt() {
    if (!export_would_overwrite_) return;
    constexpr const char* kTitle = "Overwrite the earlier export?";
    if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    const auto& existing = *export_would_overwrite_;
    ImGui::Text("%zu file(s) of this export exist already:", existing.size());
    constexpr std::size_t kListed = 6;
    for (std::size_t i = 0; i < std::min(existing.size(), kListed); ++i)
        ImGui::BulletText("%s", existing[i].c_str());
    if (existing.size() > kListed) ImGui::BulletText("and %zu more", existing.size() - kListed);
    const bool overwrite = ImGui::Button("overwrite");
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    probes_.print_widget("export_overwrite", {0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)});
    ImGui::SameLine();
    const bool cancel = ImGui::Button("cancel");
    if (overwrite || cancel) {
        export_would_overwrite_.reset();
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    if (overwrite) export_to(export_base_, true);
    if (cancel) message_ = "export cancelled: nothing was overwritten";
}

// The weights file the renderer (--weights) and --apply read, as --export-weights writes it.
void TrainerApp::choose_export_weights() {
    const ExportSource source = export_source(*engine_);
    if (trained_materials(source) == 0) {
        message_ = "no weights to export yet (paint both paints first)";
        return;
    }
    try {
        const auto path =
            choose_save_path("Export weights", volume_stem() + "-weights.json", weights_filters());
        if (!path) return;
        export_weights(source, *path);
        message_ = "wrote " + *path + " (volpaint-renderer --weights, volpaint-trainer --apply)";
    } catch (const std::exception& e) {
        message_ = e.what();
    }
}

SessionView TrainerApp::view_state() const {
    SessionView v;
    v.cursor = cursor_;
    v.brush_radius = brush_radius_;
    v.paint = paint_ == Paint::Material ? "material" : "not material";
    v.tool = tool_ == Tool::Brush ? "brush" : "eraser";
    v.mode = name_of(kViewModes, view_);
    v.shown_material = shown_material_;
    for (const SlicerView& s : slicers_)
        v.slicers[std::size_t(s.plane)] = {s.zoom, s.pan.x, s.pan.y};
    v.grey_window = std::array<float, 2>{grey_window_.lo, grey_window_.hi};
    return v;
}

// A view saved for this volume; what no longer fits it (a slice past the end, a material that
// is gone) is clamped rather than refused, since the rest of the view is still worth having.
void TrainerApp::restore_view(const SessionView& v) {
    const Dims d = engine_->dims();
    const std::int64_t n[3] = {d.x, d.y, d.z};
    auto c = v.cursor;
    for (int a = 0; a < 3; ++a) c[a] = std::clamp<std::int64_t>(c[a], 0, n[a] - 1);
    set_cursor(c);
    brush_radius_ = std::clamp(v.brush_radius, 0.5f, max_brush());
    paint_ = v.paint == "material" ? Paint::Material : Paint::Background;
    tool_ = v.tool == "brush" ? Tool::Brush : Tool::Eraser;
    view_ = value_named(kViewModes, v.mode).value_or(ClassifiedView::SideBySide);
    shown_material_ = std::min(v.shown_material, engine_->materials().size() - 1);
    for (SlicerView& s : slicers_) {
        const SlicerPose& pose = v.slicers[std::size_t(s.plane)];
        s.set_pose(pose.zoom, {pose.pan_x, pose.pan_y});
    }
    if (v.grey_window && (*v.grey_window)[1] > (*v.grey_window)[0])
        grey_window_ = {(*v.grey_window)[0], (*v.grey_window)[1]};
    mark_all(true, true);
    std::printf(
        "view restored: slices %lld %lld %lld, brush %.1f, %s, zoom %.2f %.2f %.2f, "
        "pan %.0f,%.0f %.0f,%.0f %.0f,%.0f\n",
        static_cast<long long>(cursor_[0]), static_cast<long long>(cursor_[1]),
        static_cast<long long>(cursor_[2]), double(brush_radius_), v.mode.c_str(),
        double(slicers_[0].zoom), double(slicers_[1].zoom), double(slicers_[2].zoom),
        double(slicers_[0].pan.x), double(slicers_[0].pan.y), double(slicers_[1].pan.x),
        double(slicers_[1].pan.y), double(slicers_[2].pan.x), double(slicers_[2].pan.y));
}

}  // namespace volpaint
