#pragma once
// The renderer's half of a volume transfer: collects VOLUME_CHUNK bytes for one volume identity,
// knows where to resume after a lost connection, and checks the content hash of the result.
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
    // The request that continues the fetch; counts a resume when the offset is nonzero.
    VolumeRequest next_request();
    // Takes one chunk; throws ProtocolError when it does not fit the volume being fetched.
    // A chunk of another volume (a stream that was replaced) is ignored.
    void accept(const VolumeChunk& chunk);
    void fail(const std::string& reason);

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
};

}  // namespace volpaint::protocol
