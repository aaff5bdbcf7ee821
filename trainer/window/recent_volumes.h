#pragma once
// The volumes a user opened lately, newest first, kept in $XDG_DATA_HOME/volpaint/recent.json
// for the window's File > Open recent. Paths are stored absolute; one that has gone away is left
// out of the menu but kept in the file (a network share may be back tomorrow) until pushed out
// by newer ones.
#include <filesystem>
#include <string>
#include <vector>

namespace volpaint {

class RecentVolumes {
  public:
    static constexpr std::size_t kMax = 10;

    // Reads `file` if it exists; an unreadable or malformed one is set aside with a message
    // (see load_error()) and the list starts empty, so a bad file never stops the window.
    explicit RecentVolumes(std::filesystem::path file);
    // The usual place, $XDG_DATA_HOME/volpaint/recent.json.
    static std::filesystem::path default_file();

    // Moves `path` (made absolute) to the front and writes the file; returns false with
    // write_error() set when the file cannot be written (the list in memory still changes).
    bool add(const std::string& path);
    // Newest first, only those that exist now.
    std::vector<std::string> existing() const;
    const std::vector<std::string>& all() const { return paths_; }
    const std::string& load_error() const { return load_error_; }
    const std::string& write_error() const { return write_error_; }

  private:
    std::filesystem::path file_;
    std::vector<std::string> paths_;
    std::string load_error_, write_error_;
};

}  // namespace volpaint
