#pragma once
// A file's (or a buffer's) bytes read a piece at a time, inflated on the way when they are gzip
// (one member or many, as parallel writers make them). Nothing past what the reader asks for is
// read or inflated, so a small file that inflates to gigabytes costs only what was asked of it.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace volpaint {

class ByteStream {
  public:
    // Throws VolumeError naming `path` when it cannot be opened.
    static ByteStream open_file(const std::string& path);
    // Over bytes held in memory (which must outlive the stream); `name` is used in errors.
    static ByteStream over(std::span<const std::uint8_t> bytes, std::string name);

    ByteStream(ByteStream&&) noexcept;
    ByteStream& operator=(ByteStream&&) noexcept;
    ~ByteStream();

    // Fills `out`; fewer bytes only at the end of the stream. Throws VolumeError naming the file
    // for a read error or a corrupt or truncated gzip stream.
    std::size_t read(std::span<std::uint8_t> out);
    // Reads and drops up to `count` bytes; returns how many there were.
    std::uint64_t skip(std::uint64_t count);
    // The bytes handed out (inflated bytes for gzip) so far.
    std::uint64_t position() const { return position_; }
    bool compressed() const;
    const std::string& name() const { return name_; }

  private:
    struct Source;
    struct Inflater;
    ByteStream(std::unique_ptr<Source> source, std::string name);
    std::size_t read_stored(std::span<std::uint8_t> out);
    std::size_t inflate_into(std::span<std::uint8_t> out);
    bool refill();

    std::unique_ptr<Source> source_;
    std::unique_ptr<Inflater> inflater_;  // null for plain bytes
    std::string name_;
    std::uint64_t position_ = 0;
};

// Reads everything left in `in`, refusing more than max_bytes (VolumeError naming the stream).
std::vector<std::uint8_t> read_all(ByteStream& in, std::uint64_t max_bytes);

}  // namespace volpaint
