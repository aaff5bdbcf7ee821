#pragma once
// The trainer's window as one object, in the shape of Dear ImGui's examples: it owns the engine,
// the window, what the UI remembers between frames and the test probes; run() is the frame loop
// and each panel is a short member function. Loading a session rebuilds the engine in here, so
// nobody outside holds one that went away: the server is handed the current engine on every call.
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "common/features/feature_spec.h"
#include "common/paint/strokes.h"
#include "common/session/session_view.h"
#include "common/volume/display_window.h"
#include "common/volume/volume_io.h"
#include "trainer/corrective/suggester.h"
#include "trainer/window/background_job.h"
#include "trainer/window/pane_mode.h"
#include "trainer/window/plane_loader.h"
#include "trainer/window/recent_volumes.h"
#include "trainer/window/serve_control.h"
#include "trainer/window/slicer_view.h"
#include "trainer/window/trainer_probes.h"
#include "trainer/window/trainer_window.h"

namespace volpaint {

class Engine;
class VolumePane;

struct WindowOptions {
    int width = 1280, height = 800;
    std::string session_path =
        "volpaint-session.vps";  // saved here, and autosaved (main: per volume)
    double autosave_seconds = 5;
    Convention convention = Convention::Radiological;  // how coronal and axial slices face
    std::string volume_path, volume_hash;              // recorded in saved sessions
    LoadOptions load;                       // how volumes opened from the window are read
    std::optional<SessionView> view;        // where the restored session left the window
    float ui_scale = 0;                     // 0: the monitor's content scale
    std::string recent_file;                // "": RecentVolumes::default_file()
    ProbeOptions probes;                    // test hooks
    PaneMode volume_pane = PaneMode::Auto;  // the 3-D view (--3d-view)
    ServeSettings serve;                    // where and how the panel's toggle serves
    bool serve_at_start = false;            // --serve: the toggle starts on
};

class TrainerApp {
  public:
    // Opens the window (and with serve_at_start, the server); throws std::runtime_error with
    // GLFW's reason, or the server's, when it cannot.
    TrainerApp(std::unique_ptr<Engine> engine, WindowOptions options);
    ~TrainerApp();
    TrainerApp(const TrainerApp&) = delete;
    TrainerApp& operator=(const TrainerApp&) = delete;

    // Trains and shows frames until the window closes (or the probes' quit time); then stops
    // training, saves what is unsaved and writes the frame log.
    void run();
    const Engine& engine() const { return *engine_; }

  private:
    using Clock = std::chrono::steady_clock;
    enum class Tool { Brush, Eraser };

    bool frame();  // true when it was the last
    void take_new_weights();
    void update_steps_per_second(Clock::time_point now);
    void autosave_if_due(Clock::time_point now);
    void finish();

    void controls_window(ImVec2 origin, ImVec2 size);
    float panel_width(ImVec2 screen) const;

    // The File menu and its work (trainer/window/trainer_app_files.cpp).
    float menu_bar();  // returns its height
    void file_menu();
    void handle_file_keys();
    void open_dropped();
    void choose_and_open(bool folder);
    void choose_and_open_session();
    void open_session_file(const std::string& path);
    void present_volume(const std::optional<SessionView>& view);
    void open_volume(const std::string& path, const std::string& session_path = "");
    // The offer shown when a volume cannot be opened before it is converted (a .nii.gz over the
    // memory budget): convert it once to BigDataViewer, with progress, then open that.
    void conversion_offer();
    void convert_and_open(const std::string& input);
    void adopt_volume(std::unique_ptr<Engine> engine, const std::string& path,
                      const std::string& hash, const std::string& session_path,
                      const std::optional<SessionView>& view);
    void save_session_as();
    std::string volume_stem() const;
    void choose_export_weights();
    void export_to(const std::string& base, bool overwrite);
    void export_overwrite_prompt();
    void start_job(std::string title, BackgroundJob::Work work);
    void poll_job();
    void poll_job_until_done();
    SessionView view_state() const;
    void note_view_change();
    void restore_view(const SessionView& view);
    void materials_panel();
    void paint_panel();
    void suggestion_panel();
    void jump_to_next_suggestion();
    void forget_suggestions();
    void slice_sliders();
    void network_panel();
    void training_panel();
    void training_status();
    // The server toggle (trainer/window/trainer_app_serve.cpp).
    void server_panel();
    void start_serving();
    void serve_or_throw();
    void stop_serving();
    void session_panel();
    void slicers_window(ImVec2 origin, ImVec2 size);

    float max_brush() const;
    void handle_keys();
    void handle_slicer_input(SlicerView& slicer, bool hovered);
    void paint_frame_path(SlicerView& s, Paint paint);
    void paint_drag(SlicerView& slicer, ImVec2 screen, Paint paint);

    void mark_all(bool paint, bool classified);
    void set_cursor(const std::array<std::int64_t, 3>& voxel);
    void scene_changed();
    void save();
    void load();
    void export_results();
    void adopt(std::unique_ptr<Engine> engine);
    void reset_grey_window();
    void orient_slicers();
    void grey_window_controls();
    void mask_import();
    void draw_brush_outline(const SlicerView& slicer, ImVec2 mouse) const;

    WindowOptions options_;
    ServeControl serve_;  // renderers get every weight version and scene change while it serves
    std::unique_ptr<Engine> engine_;
    TrainerWindow window_;  // before the slicers: their textures need its GL context
    TrainerProbes probes_;
    std::unique_ptr<VolumePane> volume_pane_;  // in the window's GL context

    // What the UI remembers between frames.
    std::array<SlicerView, 3> slicers_;
    std::unique_ptr<PlaneLoader> planes_;   // the engine's: made anew with each volume
    PlaneClassifier classifier_;            // level-0 planes of a volume read in pieces
    std::array<std::int64_t, 3> cursor_{};  // the voxel where the three planes meet
    DisplayWindow grey_window_;             // of the grey slices: display only
    std::array<char, 512> mask_path_{};     // the panel's "paint from mask" field
    bool help_open_ = false;                // the keys-and-mouse overlay (F1, ?)
    Paint paint_ = Paint::Material;
    Tool tool_ = Tool::Brush;
    float brush_radius_ = 3;
    ClassifiedView view_ = ClassifiedView::SideBySide;
    std::size_t shown_material_ = 0;  // whose classification the slicers show
    FeatureSpec pending_spec_;
    int pending_hidden_ = 8;
    std::string message_;
    std::string conversion_offer_;  // the file conversion_offer() asks about, or ""
    char name_edit_[64] = {};

    // Where to paint next: ranked when "next" is pressed after the paint changed, kept warm
    // (its second network) until the engine or its network is replaced.
    std::optional<Suggester> suggester_;
    std::vector<Suggestion> suggestions_;
    std::size_t next_suggestion_ = 0;
    std::size_t suggested_for_strokes_ = 0;       // the live material's stroke count when ranked
    std::optional<Suggestion> shown_suggestion_;  // the marker on the slicers

    RecentVolumes recent_;
    std::unique_ptr<BackgroundJob> job_;      // opening a volume or exporting; one at a time
    bool resume_training_after_job_ = false;  // an export paused it
    std::string export_base_;  // folder/name of the last export, where the next dialog starts
    // An export whose files exist already, waiting for "overwrite" or "cancel".
    std::optional<std::vector<std::string>> export_would_overwrite_;
    ImVec2 slicers_min_{0, 0}, slicers_size_{0, 0};  // where the job's progress shows

    bool unsaved_ = false;
    SessionView saved_view_;  // the view as last saved or loaded: a change marks unsaved_
    Clock::time_point last_save_ = Clock::now();
    bool classified_stale_ = false;
    Clock::time_point last_classified_ = Clock::now();
    Clock::time_point last_frame_ = Clock::now();
    std::int64_t last_steps_ = 0;
    double steps_per_second_ = 0;
    Clock::time_point rate_clock_ = Clock::now();
};

}  // namespace volpaint
