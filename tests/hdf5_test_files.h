#pragma once
// The HDF5 files h5py writes for the tests (tests/data/write_hdf5_volumes.py), made once per
// process of the test binary in a folder of its own, and that script's check of written files.
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace volpaint::testing {

class Hdf5Files {
  public:
    static constexpr const char* kPython = "/usr/bin/python3";  // Debian's, which holds h5py

    // Why the files cannot be made here, or "".
    static std::string reason_missing() {
        if (std::system((std::string(kPython) + " -c 'import h5py' >/dev/null 2>&1").c_str()) != 0)
            return "Debian's python3 with h5py (python3-h5py) is not installed";
        if (!std::filesystem::exists(dir() / "index.json") &&
            std::system((command("write") + " " + dir().string()).c_str()) != 0)
            return "write_hdf5_volumes.py failed";
        return "";
    }
    static std::filesystem::path dir() {
        return std::filesystem::path(VOLPAINT_SCRATCH_DIR) /
               ("hdf5_files_" + std::to_string(::getpid()));
    }
    static void remove() { std::filesystem::remove_all(dir()); }
    static nlohmann::json index() {
        std::ifstream in(dir() / "index.json");
        return nlohmann::json::parse(in);
    }
    static std::vector<std::byte> bytes(const std::filesystem::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::vector<std::byte> out;
        for (char c; in.get(c);) out.push_back(static_cast<std::byte>(c));
        return out;
    }
    // "ok ..." and true when the script finds `xml` a well-made BigDataViewer pyramid (level 0
    // equal to `reference`, uint16 x fastest, when given); its complaint otherwise.
    static std::pair<bool, std::string> check_bdv(const std::string& xml,
                                                  const std::string& reference = "") {
        const auto out = (dir() / "check.txt").string();
        const int status = std::system(
            (command("check-bdv") + " " + xml + " " + reference + " >" + out + " 2>&1").c_str());
        std::ifstream in(out);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        return {status == 0, text};
    }

  private:
    static std::string command(const std::string& verb) {
        return std::string(kPython) + " " VOLPAINT_SOURCE_DIR "/tests/data/write_hdf5_volumes.py " +
               verb;
    }
};

}  // namespace volpaint::testing
