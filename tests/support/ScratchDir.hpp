#pragma once
// A scratch folder under the system temporary directory, removed afterwards;
// shared by the tests that write dictionaries or case files.
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace sph::testsupport {

struct TempDir {
    std::filesystem::path root;
    explicit TempDir(const std::string& tag = "sphTest") {
        std::random_device rd;
        root = std::filesystem::temp_directory_path() / (tag + "-" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(root);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(root, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    std::string str() const { return root.string(); }
    // Writes `text` to root/rel (creating folders) and returns the full path.
    std::string write(const std::string& rel, const std::string& text) const {
        const std::filesystem::path p = root / rel;
        std::filesystem::create_directories(p.parent_path());
        std::ofstream(p) << text;
        return p.string();
    }
};

}  // namespace sph::testsupport
