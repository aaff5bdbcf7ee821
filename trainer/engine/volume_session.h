#pragma once
// Opening a volume to paint on, the same from the command line and from the window's File menu:
// the volume read (or, over the memory budget, opened to be read in pieces) and hashed, its session
// found (the one named, else its own per-volume one, session_location.h), and the engine restored
// from that session or made new.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/features/feature_spec.h"
#include "common/learning/network_trainer.h"
#include "common/session/session.h"
#include "common/volume/volume_io.h"
#include "trainer/engine/engine.h"

namespace volpaint {

struct OpenedVolume {
    std::unique_ptr<Engine> engine;
    std::string hash;                 // source_hash of the voxels (engine_volume.h)
    std::string session_path;         // where the session was read from, or will be saved
    bool restored = false;            // the engine came from that session
    std::optional<SessionView> view;  // where the restored session left the window
};

struct VolumeSessionRequest {
    std::string volume_path;
    std::string session_path;  // empty: the volume's own session
    LoadOptions load;
    // A new engine's features (from the volume, or its overview where it is read in pieces: the
    // window keeps the previous volume's spec only when the channels agree) and training.
    std::function<FeatureSpec(const Volume&)> spec_for;
    TrainingOptions training;
};

// Each step as it starts, with the fraction done (the window's progress bar); may throw to stop.
using OpenProgress = std::function<void(const std::string& step, double fraction)>;

// Throws naming the file and the reason: a volume that cannot be read, a session that cannot be
// read, or a session of another volume (both hashes named).
OpenedVolume open_volume_session(const VolumeSessionRequest& request,
                                 const OpenProgress& progress = {});

}  // namespace volpaint
