#pragma once
// Where the pyramid cache of a file that has only level 0 lives, and which input it was made
// from. Beside the input when its folder is writable (NAME.pyramid.xml + NAME.pyramid.h5, NAME
// the input's whole file name), else under $XDG_CACHE_HOME/volpaint/pyramids (default
// ~/.cache/volpaint/pyramids), named after the input's absolute path. Either way the cache
// records the input's identity (absolute path, size, modification time), so a changed input is
// never served a stale pyramid.
#include <filesystem>
#include <optional>
#include <string>

namespace volpaint {

// $XDG_CACHE_HOME/volpaint/pyramids, else $HOME/.cache/volpaint/pyramids. Throws VolumeError
// naming `input` when neither variable is set.
std::filesystem::path user_pyramid_cache_dir(const std::string& input);

// The cache's XML for `input` under `cache_dir`: NAME-HASH.pyramid.xml, HASH of the absolute path
// (two files of one name in different folders get different caches). `volume` names one of the
// several volumes a file may hold (an HDF5 dataset, "/raw"): NAME-raw-HASH.pyramid.xml.
std::string pyramid_cache_xml_in(const std::filesystem::path& cache_dir, const std::string& input,
                                 const std::string& volume = "");

// Beside the input when its folder is writable (NAME[-volume].pyramid.xml), else
// pyramid_cache_xml_in(user cache dir).
std::string pyramid_cache_xml(const std::string& input, const std::string& volume = "");

// The lock file two processes building the cache at `cache_xml` meet on, under the user cache
// dir (locks/NAME-HASH.lock: nothing beside the input); nullopt where there is no user cache dir.
std::optional<std::string> pyramid_lock_path(const std::string& cache_xml);

// "path P size S mtime T" of a file (and of the other half of a .hdr/.img pair); for a folder (a
// TIFF stack) the sum of its files' sizes and the latest modification time among them and the
// folder. Throws VolumeError naming the input
// when it cannot be examined.
std::string input_identity(const std::string& input);

}  // namespace volpaint
