#include "protocol/volume_fetch.h"

#include <cstring>
#include <stdexcept>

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

void VolumeFetch::start(const VolumeIdentity& identity) {
    if (identity.dims.count() <= 0)
        throw std::invalid_argument("volume fetch: the scene names no volume");
    identity_ = identity;
    progress_ = FetchProgress{FetchState::Fetching, 0, identity.voxel_bytes(), 0, 0, {}};
    done_.reset();
    try {
        building_ = std::make_unique<Volume>(identity.dims, identity.channels, identity.spacing);
    } catch (const std::bad_alloc&) {
        fail("cannot allocate " + std::to_string(identity.voxel_bytes()) + " bytes for the volume");
        return;
    }
    try {
        building_->source.datatype = data_type_from_string(identity.datatype);
    } catch (const std::invalid_argument&) {
        building_->source.datatype = DataType::Float32;  // the voxels are float32 regardless
    }
}

VolumeRequest VolumeFetch::next_request() {
    if (progress_.received > 0) ++progress_.resumes;
    return {identity_.hash, progress_.received, 0};
}

void VolumeFetch::accept(const VolumeChunk& chunk) {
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
    auto* dst = reinterpret_cast<std::uint8_t*>(building_->data().data());
    std::memcpy(dst + chunk.offset, chunk.bytes.data(), chunk.bytes.size());
    progress_.received = end;
    if (progress_.received == progress_.total) finish();
}

void VolumeFetch::finish() {
    const std::uint64_t got = volume_hash(*building_);
    if (got != identity_.hash) {
        fail("hash mismatch: the scene says " + format_volume_hash(identity_.hash) +
             ", the bytes received hash to " + format_volume_hash(got));
        return;
    }
    progress_.state = FetchState::Done;
    done_ = std::move(building_);
}

void VolumeFetch::fail(const std::string& reason) {
    progress_.state = FetchState::Failed;
    progress_.error = reason;
    building_.reset();
}

}  // namespace volpaint::protocol
