#include "common/volume/inflated_size.h"

#include <algorithm>
#include <fstream>
#include <vector>

#include <zlib.h>

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

struct Inflater {
    z_stream zs{};
    bool open = false;
    ~Inflater() {
        if (open) inflateEnd(&zs);
    }
};

}  // namespace

InflatedSize inflated_size(const std::string& path, std::uint64_t offset, std::uint64_t length,
                           std::uint64_t stop_after) {
    std::ifstream in(path, std::ios::binary);
    if (!in || !in.seekg(static_cast<std::streamoff>(offset)))
        throw VolumeError(path, "cannot read its compressed voxels");
    Inflater s;
    // 15 + 32: a zlib or a gzip header, as MetaIO accepts.
    if (inflateInit2(&s.zs, 15 + 32) != Z_OK) throw VolumeError(path, "cannot start inflate");
    s.open = true;
    std::vector<unsigned char> input(1 << 16), output(1 << 18);
    std::uint64_t left = length ? length : UINT64_MAX;
    InflatedSize result;
    int rc = Z_OK;
    while (rc != Z_STREAM_END && result.bytes <= stop_after) {
        if (s.zs.avail_in == 0) {
            in.read(reinterpret_cast<char*>(input.data()),
                    static_cast<std::streamsize>(std::min<std::uint64_t>(input.size(), left)));
            const auto got = static_cast<uInt>(in.gcount());
            if (got == 0) {
                result.problem = "the compressed stream is cut short";
                return result;
            }
            left -= got;
            s.zs.next_in = input.data();
            s.zs.avail_in = got;
        }
        s.zs.next_out = output.data();
        s.zs.avail_out = static_cast<uInt>(output.size());
        rc = inflate(&s.zs, Z_NO_FLUSH);
        result.bytes += output.size() - s.zs.avail_out;
        if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
            result.problem = std::string("corrupt compressed stream: ") +
                             (s.zs.msg ? s.zs.msg : "inflate error " + std::to_string(rc));
            return result;
        }
    }
    result.complete = rc == Z_STREAM_END;
    return result;
}

}  // namespace volpaint
