#pragma once
// A painting session on disk: which volume, the feature spec, the training options, and per
// material its look, its strokes and its newest weights. One file: a small binary frame holding a
// JSON document and the float32 weights, written atomically (temporary file, fsync, rename) so
// that a crash leaves the previous session intact. Truncated, corrupt or foreign files are refused
// with a message naming the file.
//
// Layout (little-endian): "VPSESS01" | u64 json bytes | u64 weight bytes | u32 CRC-32 of both |
// JSON (UTF-8) | weights. The JSON ("format": "volpaint-session/2") is written by each type's own
// to_json (FeatureSpec, TrainingOptions, MaterialStyle, Stroke); the weights are WeightSet binary
// records (common/learning/weight_set.h), each material's JSON naming the byte offset of its own.
// volpaint-session/1 files (floats only, shapes in the JSON, no undo groups, no average_steps)
// still load.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/learning/network_trainer.h"
#include "common/learning/weight_set.h"
#include "common/paint/material.h"
#include "common/paint/strokes.h"
#include "common/session/session_view.h"
#include "common/volume/volume.h"

namespace volpaint {

class SessionError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct SessionMaterial {
    std::uint32_t id = 0;
    MaterialStyle style;
    bool frozen = false;
    std::vector<Stroke> strokes;           // Paint::None = erase
    std::vector<std::size_t> action_ends;  // undo groups: strokes[ends[k-1], ends[k])
    std::optional<WeightSet> weights;      // the live material's training resumes from these
    bool operator==(const SessionMaterial&) const = default;
};

struct Session {
    std::string volume_path;
    std::string volume_hash;  // format_volume_hash of the volume; checked on load
    Dims dims;
    int channels = 1;
    FeatureSpec spec;
    TrainingOptions training;
    std::uint64_t version = 0;  // newest weight version handed out
    std::vector<SessionMaterial> materials;
    std::optional<SessionView> view;  // the window's, when a window saved it
    bool operator==(const Session&) const = default;
};

// Throws SessionError naming the file: a session that load_session would refuse (no material,
// undo groups past the strokes, invalid weights) is not written, and the previous file stays.
void save_session(const std::string& path, const Session& session);
// Throws SessionError naming the file and, for a bad document, the field.
Session load_session(const std::string& path);

}  // namespace volpaint
