#include "protocol/volume_fetch.h"

#include <cstring>
#include <stdexcept>
#include <utility>

#include "common/base/enum_names.h"
#include "common/volume/volume_hash.h"

namespace volpaint::protocol {

namespace {
constexpr EnumName<FetchState> kFetchStateNames[] = {
    {FetchState::Idle, "idle"},
    {FetchState::Fetching, "fetching"},
    {FetchState::Done, "done"},
    {FetchState::Failed, "failed"},
};
}  // namespace

std::string to_string(FetchState state) {
    return name_of(kFetchStateNames, state);
}

void VolumeFetch::start(const VolumeIdentity& identity, std::uint64_t max_bytes) {
    if (identity.dims.count() <= 0)
        throw std::invalid_argument("volume fetch: the scene names no volume");
    identity_ = identity;
    progress_ = FetchProgress{FetchState::Fetching, 0, identity.voxel_bytes(), 0, 0, {}};
    done_.reset();
    building_ = {};
    if (max_bytes && identity.voxel_bytes() > max_bytes) {
        // Checked before any allocation: the scene alone must not cost gigabytes.
        fail("the scene's volume needs " + std::to_string(identity.voxel_bytes()) +
             " bytes, more than the limit of " + std::to_string(max_bytes));
        return;
    }
    try {
        building_.reserve(identity.voxel_bytes() / sizeof(float));  // address space only
    } catch (const std::exception&) {
        fail("cannot allocate " + std::to_string(identity.voxel_bytes()) + " bytes for the volume");
        return;
    }
    try {
        datatype_ = data_type_from_string(identity.datatype);
    } catch (const std::invalid_argument&) {
        datatype_ = DataType::Float32;  // the voxels are float32 regardless
    }
}

VolumeRequest VolumeFetch::next_request() {
    if (progress_.received > 0) ++progress_.resumes;
    requested_ = answer_pending_ = true;
    return {identity_.hash, progress_.received, 0};
}

void VolumeFetch::forget_request() {
    stale_answer_pending_ = answer_pending_;
    requested_ = answer_pending_ = false;
}

void VolumeFetch::unavailable(const std::string& reason, bool scene_names_it) {
    const bool stale = std::exchange(stale_answer_pending_, false);
    if (stale || !active() || !scene_names_it) return;
    answer_pending_ = false;
    fail(reason);
}

void VolumeFetch::accept(const VolumeChunk& chunk) {
    if (chunk.hash == identity_.hash)
        answer_pending_ = false;
    else
        stale_answer_pending_ = false;  // the old request was answered with chunks
    if (!active() || chunk.hash != identity_.hash) return;
    if (chunk.total != progress_.total)
        throw ProtocolError(ErrorCode::BadPayload, "VOLUME_CHUNK: server sends a volume of " +
                                                       std::to_string(chunk.total) +
                                                       " bytes, the scene says " +
                                                       std::to_string(progress_.total));
    // Chunks come in order; one that starts past what we hold would leave a hole.
    if (chunk.offset > progress_.received)
        throw ProtocolError(ErrorCode::BadPayload,
                            "VOLUME_CHUNK: bytes from " + std::to_string(chunk.offset) +
                                " arrive before bytes from " + std::to_string(progress_.received));
    progress_.chunk_bytes += chunk.bytes.size();
    const std::uint64_t end = chunk.offset + chunk.bytes.size();
    if (end <= progress_.received) return;  // already held (a replaced request's tail)
    // Whole floats covering the bytes held so far; only this new tail is zero-filled.
    building_.resize(std::size_t((end + sizeof(float) - 1) / sizeof(float)));
    auto* dst = reinterpret_cast<std::uint8_t*>(building_.data());
    std::memcpy(dst + chunk.offset, chunk.bytes.data(), chunk.bytes.size());
    progress_.received = end;
    if (progress_.received == progress_.total) finish();
}

void VolumeFetch::finish() {
    auto volume = std::make_unique<Volume>(identity_.dims, identity_.channels, identity_.spacing,
                                           std::move(building_));
    volume->source.datatype = datatype_;
    const std::uint64_t got = volume_hash(*volume);
    if (got != identity_.hash) {
        fail("hash mismatch: the scene says " + format_volume_hash(identity_.hash) +
             ", the bytes received hash to " + format_volume_hash(got));
        return;
    }
    progress_.state = FetchState::Done;
    done_ = std::move(volume);
}

void VolumeFetch::fail(const std::string& reason) {
    progress_.state = FetchState::Failed;
    progress_.error = reason;
    building_ = {};
}

}  // namespace volpaint::protocol
