#pragma once
// Text helpers for the readers of detached headers (MetaImage, NRRD): a header's first bytes,
// trimmed lines and their whitespace-separated words.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace volpaint {

// Up to `max_bytes` from the start of `path` (a header, possibly followed by voxels); when the
// file is longer, only through the last line end within them, so no name is read cut short.
std::string header_prefix(const std::string& path, std::uint64_t max_bytes);

// Without leading white space, nor trailing white space and unprintable bytes (a "\r").
std::string_view trimmed_text(std::string_view text);

std::vector<std::string_view> words_of(std::string_view text);

}  // namespace volpaint
