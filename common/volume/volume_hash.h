#pragma once
// The content hash that names a volume on the wire: the trainer puts it in SCENE, a renderer checks
// a local --volume file or a fetched volume against it.
//
// Algorithm (stable, part of the protocol): XXH64 with seed 0 over a canonical byte string
//   "VPVOLH01"                      8 ASCII bytes (tag and layout version)
//   dims x, y, z                    3 x int64, little-endian
//   channels                        int32, little-endian
//   spacing x, y, z                 3 x float32, little-endian IEEE-754
//   voxels                          dims.count() * channels float32, little-endian IEEE-754 bits
//                                   exactly as stored (channel fastest, then x, y, z)
// The datatype on disk is not hashed: two files with the same float voxels are the same volume.
// XXH64 runs at several GB/s, so a 256^3 volume (64 MiB of floats) hashes in tens of milliseconds.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "common/volume/volume.h"

namespace volpaint {

// Streaming XXH64 from Debian's libxxhash, so header and voxels hash as one string.
class Xxh64 {
  public:
    explicit Xxh64(std::uint64_t seed = 0);
    ~Xxh64();
    Xxh64(const Xxh64&) = delete;
    Xxh64& operator=(const Xxh64&) = delete;
    void update(std::span<const std::uint8_t> bytes);
    std::uint64_t digest() const;

  private:
    struct State;
    std::unique_ptr<State> state_;
};

std::uint64_t xxh64(std::span<const std::uint8_t> bytes, std::uint64_t seed = 0);

std::uint64_t volume_hash(const Volume& volume);

// "xxh64:" followed by 16 lower-case hex digits: how SCENE and the tools print a hash.
std::string format_volume_hash(std::uint64_t hash);
// Throws std::invalid_argument naming the text when it is not in that form.
std::uint64_t parse_volume_hash(const std::string& text);

}  // namespace volpaint
