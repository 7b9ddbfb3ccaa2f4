// A unique temporary directory for ipc endpoints, removed at the end of the test.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace nb::test {

class TempDir {
public:
    TempDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "nbclient-XXXXXX").string();
        char* made = ::mkdtemp(pattern.data());
        _path = made ? made : "";
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(_path, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return _path; }
    std::string endpoint(const std::string& name = "viewer") const {
        return "ipc://" + _path + "/" + name;
    }

private:
    std::string _path;
};

}  // namespace nb::test
