#include "common/volume/deflate_writer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include <libdeflate.h>
#include <zlib.h>

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};
using Compressor = std::unique_ptr<libdeflate_compressor, CompressorDeleter>;

Compressor make_compressor(int level, const std::string& name) {
    if (level < 1 || level > 12)
        throw VolumeError(name, "gzip level " + std::to_string(level) + " is outside 1..12");
    Compressor c(libdeflate_alloc_compressor(level));
    if (!c) throw VolumeError(name, "cannot start gzip compression (out of memory)");
    return c;
}

// Bits per byte the piece's own Huffman code would need (Shannon's bound of the byte histogram).
double byte_entropy_bits(std::span<const std::uint8_t> bytes) {
    if (bytes.empty()) return 0;
    std::array<std::size_t, 256> freq{};
    for (const std::uint8_t b : bytes) ++freq[b];
    double bits = 0;
    for (const std::size_t f : freq)
        if (f > 0) {
            const double p = double(f) / double(bytes.size());
            bits -= p * std::log2(p);
        }
    return bits;
}

struct DeflateEnd {
    void operator()(z_stream* z) const { deflateEnd(z); }
};

// A gzip member of literals only, each block with its own Huffman code: zlib's Z_HUFFMAN_ONLY.
// For float32 voxels, whose low bytes are noise, a match search buys nothing (0.90 of a
// probability volume either way) at several times the time.
std::vector<std::uint8_t> literals_only_member(std::span<const std::uint8_t> piece) {
    if (piece.size() > std::numeric_limits<uInt>::max())
        throw std::runtime_error("gzip piece over 4 GiB");
    z_stream z{};
    constexpr int kGzipWindow = 15 + 16;  // a 32 KiB window, with the gzip header and trailer
    if (deflateInit2(&z, 1, Z_DEFLATED, kGzipWindow, 8, Z_HUFFMAN_ONLY) != Z_OK)
        throw std::runtime_error("cannot start zlib compression (out of memory)");
    const std::unique_ptr<z_stream, DeflateEnd> end(&z);
    std::vector<std::uint8_t> out(deflateBound(&z, uLong(piece.size())));
    z.next_in = const_cast<Bytef*>(piece.data());  // zlib's API is not const; it only reads
    z.avail_in = uInt(piece.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    // The bound is the worst case, so anything but the stream's end cannot happen; checked all
    // the same.
    if (deflate(&z, Z_FINISH) != Z_STREAM_END)
        throw std::runtime_error("gzip member did not fit its bound");
    out.resize(z.total_out);
    return out;
}

// Matches pay where bytes repeat (label maps, masks, integer scans); the low bytes of float
// voxels are noise and never repeat, and there literals alone leave about the same size three
// times faster. A sample at the piece's start decides: the match search when its output is clearly
// smaller than literals alone can be.
bool matches_pay(libdeflate_compressor* c, std::span<const std::uint8_t> piece) {
    constexpr std::size_t kSampleBytes = 64 * 1024;
    const auto sample = piece.first(std::min(piece.size(), kSampleBytes));
    if (sample.empty()) return false;
    std::vector<std::uint8_t> out(libdeflate_deflate_compress_bound(c, sample.size()));
    const std::size_t with_matches =
        libdeflate_deflate_compress(c, sample.data(), sample.size(), out.data(), out.size());
    // A Huffman code spends at least one bit on every byte, whatever the entropy says.
    const double literals_only =
        std::max(1.0, byte_entropy_bits(sample)) / 8 * double(sample.size());
    // Matches cost several times the time of literals alone: they must save a fifth of the size.
    return with_matches != 0 && double(with_matches) < 0.8 * literals_only;
}

std::vector<std::uint8_t> compress_member(libdeflate_compressor* c,
                                          std::span<const std::uint8_t> piece) {
    if (!matches_pay(c, piece)) return literals_only_member(piece);
    std::vector<std::uint8_t> out(libdeflate_gzip_compress_bound(c, piece.size()));
    const std::size_t size =
        libdeflate_gzip_compress(c, piece.data(), piece.size(), out.data(), out.size());
    // The bound is the worst case, so 0 (did not fit) cannot happen; checked all the same.
    if (size == 0) throw std::runtime_error("gzip member did not fit its bound");
    out.resize(size);
    return out;
}

// The pieces handed out one at a time to every thread. A failure stops every thread at its next
// piece; it is kept and rethrown on the calling thread, since an exception may not leave a
// worker.
class MemberWork {
  public:
    MemberWork(std::span<const std::uint8_t> bytes, std::size_t member_bytes)
        : bytes_(bytes),
          member_bytes_(member_bytes),
          members_(std::max<std::size_t>(1, (bytes.size() + member_bytes - 1) / member_bytes)),
          ready_(members_.size()) {}

    // Compresses pieces until none is left (or one failed), calling `after_each` after each.
    void run(libdeflate_compressor* c, const std::function<void()>& after_each) {
        for (std::size_t i = next_++; i < members_.size() && !failed_; i = next_++) {
            try {
                const std::size_t begin = std::min(bytes_.size(), i * member_bytes_);
                const std::size_t end = std::min(bytes_.size(), begin + member_bytes_);
                members_[i] = compress_member(c, bytes_.subspan(begin, end - begin));
            } catch (...) {
                keep_failure(std::current_exception());
            }
            ++done_;
            ready_[i].store(true, std::memory_order_release);
            if (after_each) after_each();
        }
    }

    // Calling thread only: hands over, in order, the members done so far and frees them.
    void deliver_ready(const MemberSink& sink) {
        while (delivered_ < members_.size() && ready_[delivered_].load(std::memory_order_acquire)) {
            if (failed_) return;  // read after `ready_`: a failed member is never handed over
            sink(members_[delivered_]);
            members_[delivered_] = {};
            ++delivered_;
        }
    }

    void stop() { failed_ = true; }
    void rethrow_failure(const std::string& name) {
        if (!failure_) return;
        try {
            std::rethrow_exception(failure_);
        } catch (const std::exception& e) {
            throw VolumeError(name, std::string("gzip compression failed: ") + e.what());
        }
    }

    double fraction_done() const { return double(done_) / double(members_.size()); }
    std::size_t member_count() const { return members_.size(); }

  private:
    void keep_failure(std::exception_ptr e) {
        const std::scoped_lock lock(failure_mutex_);
        if (!failure_) failure_ = e;
        failed_ = true;
    }

    std::span<const std::uint8_t> bytes_;
    std::size_t member_bytes_;
    std::vector<std::vector<std::uint8_t>> members_;
    std::vector<std::atomic<bool>> ready_;
    std::size_t delivered_ = 0;
    std::atomic<std::size_t> next_{0}, done_{0};
    std::atomic<bool> failed_{false};
    std::mutex failure_mutex_;
    std::exception_ptr failure_;
};

int thread_count(const GzipOptions& options, std::size_t members) {
    const int wanted = options.threads > 0
                           ? options.threads
                           : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return static_cast<int>(std::min<std::size_t>(members, static_cast<std::size_t>(wanted)));
}

}  // namespace

void gzip_members(std::span<const std::uint8_t> bytes, const std::string& name,
                  const GzipOptions& options, const MemberSink& sink,
                  const CompressionProgress& progress) {
    if (options.member_bytes == 0) throw VolumeError(name, "gzip member size must be positive");
    MemberWork work(bytes, options.member_bytes);
    const int threads = thread_count(options, work.member_count());
    // Every compressor is made here, so running out of memory throws on this thread.
    std::vector<Compressor> compressors;
    for (int t = 0; t < threads; ++t) compressors.push_back(make_compressor(options.level, name));
    {
        std::vector<std::jthread> helpers;
        for (int t = 1; t < threads; ++t)
            helpers.emplace_back([&work, c = compressors[t].get()] { work.run(c, {}); });
        // Only the calling thread writes and reports, so neither callback needs a lock.
        const auto hand_over = [&] {
            work.deliver_ready(sink);
            if (progress) progress(work.fraction_done());
        };
        try {
            work.run(compressors[0].get(), hand_over);
        } catch (...) {
            work.stop();  // the sink failed: the helpers stop at their next piece
            throw;
        }
    }  // the helpers join here
    work.rethrow_failure(name);
    work.deliver_ready(sink);  // the members the helpers finished last
    if (progress) progress(1.0);
}

std::vector<std::vector<std::uint8_t>> gzip_members(std::span<const std::uint8_t> bytes,
                                                    const std::string& name,
                                                    const GzipOptions& options) {
    std::vector<std::vector<std::uint8_t>> members;
    gzip_members(bytes, name, options, [&members](std::span<const std::uint8_t> m) {
        members.emplace_back(m.begin(), m.end());
    });
    return members;
}

}  // namespace volpaint
