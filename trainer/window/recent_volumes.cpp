#include "trainer/window/recent_volumes.h"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/base/file_bytes.h"
#include "common/base/user_dirs.h"

namespace volpaint {

namespace {

std::vector<std::string> read_list(const std::filesystem::path& file) {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);  // throws on malformed text
    if (!j.is_object() || j.value("format", "") != "volpaint-recent/1" || !j.contains("volumes"))
        throw std::invalid_argument("not a volpaint-recent/1 document");
    auto paths = j.at("volumes").get<std::vector<std::string>>();
    if (paths.size() > RecentVolumes::kMax) paths.resize(RecentVolumes::kMax);
    return paths;
}

}  // namespace

RecentVolumes::RecentVolumes(std::filesystem::path file) : file_(std::move(file)) {
    if (!std::filesystem::exists(file_)) return;
    try {
        paths_ = read_list(file_);
    } catch (const std::exception& e) {
        load_error_ =
            file_.string() + ": recent volumes not read (" + e.what() + "); the list starts again";
    }
}

std::filesystem::path RecentVolumes::default_file() {
    return user_data_dir() / "recent.json";
}

bool RecentVolumes::add(const std::string& path) {
    const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
    std::erase(paths_, absolute);
    paths_.insert(paths_.begin(), absolute);
    if (paths_.size() > kMax) paths_.resize(kMax);
    const nlohmann::json j = {{"format", "volpaint-recent/1"}, {"volumes", paths_}};
    try {
        std::filesystem::create_directories(file_.parent_path());
        const std::string text = j.dump(2) + "\n";
        write_file_atomically(file_.string(),  // 0600: it names the scans a user opened
                              {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()},
                              false, 0600);
        write_error_.clear();
        return true;
    } catch (const std::exception& e) {
        write_error_ = e.what();
        return false;
    }
}

std::vector<std::string> RecentVolumes::existing() const {
    std::vector<std::string> out;
    std::copy_if(paths_.begin(), paths_.end(), std::back_inserter(out),
                 [](const std::string& p) { return std::filesystem::exists(p); });
    return out;
}

}  // namespace volpaint
