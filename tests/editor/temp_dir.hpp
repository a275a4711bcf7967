// tests/editor/temp_dir.hpp: a temporary folder per use for the editor's file tests (keymap, settings,
// autosave), removed with the object; and reading a file back whole.
#pragma once

#include <sketchform/io/atomic_file.hpp>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace sf::editor::test {

class TempDir {
public:
    // <tmp>/sf-<name>-test-<pid>-<n>, empty; created unless `create` is false (a test of code that
    // creates its own folder).
    explicit TempDir(std::string_view name, bool create = true) {
        path_ = std::filesystem::temp_directory_path() /
                ("sf-" + std::string(name) + "-test-" + std::to_string(::getpid()) + "-" +
                 std::to_string(counter_++));
        std::filesystem::remove_all(path_);
        if (create) std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

private:
    static inline int counter_ = 0;
    std::filesystem::path path_;
};

// The file's bytes (at most 1 MiB), or empty when it cannot be read.
inline std::string read(const std::filesystem::path& path) {
    Result<std::string> text = readFile(path, 1 << 20);
    return text.ok() ? *text : std::string();
}

}  // namespace sf::editor::test
