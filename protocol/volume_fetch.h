#pragma once
// The renderer's half of a volume transfer: collects VOLUME_CHUNK bytes for one volume identity,
// knows where to resume after a lost connection, checks the content hash of the result, and keeps
// which request the server still owes an answer to on the connection now open.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/volume/volume.h"
#include "protocol/messages.h"
#include "protocol/scene.h"

namespace volpaint::protocol {

enum class FetchState { Idle, Fetching, Done, Failed };
std::string to_string(FetchState state);

struct FetchProgress {
    FetchState state = FetchState::Idle;
    std::uint64_t received = 0;  // contiguous bytes from the start
    std::uint64_t total = 0;
    std::uint64_t chunk_bytes = 0;  // received over every connection; == total when no byte
                                    // came twice
    int resumes = 0;                // requests that continued at a nonzero offset
    std::string error;              // why it failed
    double fraction() const { return total ? double(received) / double(total) : 0.0; }
};

class VolumeFetch {
  public:
    // Starts over for this volume (allocates it), or fails at once, naming the sizes, when its
    // float32 voxels exceed max_bytes (0: no limit). Throws std::invalid_argument for an
    // identity with no voxels.
    void start(const VolumeIdentity& identity, std::uint64_t max_bytes = 0);
    bool failed() const { return progress_.state == FetchState::Failed; }
    // The request that continues the fetch, sent on this connection from now on; counts a resume
    // when the offset is nonzero.
    VolumeRequest next_request();
    // Takes one chunk; throws ProtocolError when it does not fit the volume being fetched.
    // A chunk of another volume (a stream that was replaced) is ignored.
    void accept(const VolumeChunk& chunk);
    void fail(const std::string& reason);

    // fetch_volume() was called: from then on the fetch follows the scene's volume.
    void follow_scene() { following_scene_ = true; }
    bool following_scene() const { return following_scene_; }

    // A new connection: nothing requested on it yet, no answer owed.
    void on_connected() { requested_ = answer_pending_ = stale_answer_pending_ = false; }
    bool requested() const { return requested_; }
    // The scene switched volumes: the request sent for the old one no longer counts, and as the
    // server answers in order, the answer it still owes (chunks of the old volume or a
    // VOLUME_UNAVAILABLE) is stale.
    void forget_request();
    // A VOLUME_UNAVAILABLE: fails the fetch with `reason` when it answers this fetch's request
    // and the server's scene names this volume (`scene_names_it`); otherwise a SCENE naming
    // another volume is on its way and restarts the fetch.
    void unavailable(const std::string& reason, bool scene_names_it);

    bool active() const { return progress_.state == FetchState::Fetching; }
    const VolumeIdentity& identity() const { return identity_; }
    const FetchProgress& progress() const { return progress_; }
    std::shared_ptr<const Volume> volume() const { return done_; }  // set once Done

  private:
    void finish();
    VolumeIdentity identity_;
    FetchProgress progress_;
    // Grows as chunks arrive (reserved, not touched, up front): a scene naming a large volume
    // costs no memory or time before its bytes come.
    std::vector<float> building_;
    DataType datatype_ = DataType::Float32;
    std::shared_ptr<const Volume> done_;
    bool following_scene_ = false;
    bool requested_ = false;       // on this connection
    bool answer_pending_ = false;  // a request sent and not yet answered
    bool stale_answer_pending_ = false;
};

}  // namespace volpaint::protocol
