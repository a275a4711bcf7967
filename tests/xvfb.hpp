// tests/xvfb.hpp: a private X server (Xvfb) for the tests that open real windows: the swapchain test and
// the editor's end-to-end test. Skipped, saying why, only when Xvfb is not installed (cmake/install-deps.sh
// installs it).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

extern char** environ;

namespace sf::test {

// The full path of `program` on $PATH, or empty.
inline std::string findOnPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::string all = path ? path : "/usr/bin:/bin";
    std::size_t start = 0;
    while (start <= all.size()) {
        const std::size_t end = std::min(all.find(':', start), all.size());
        const std::filesystem::path candidate =
            std::filesystem::path(all.substr(start, end - start)) / program;
        if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
        start = end + 1;
    }
    return {};
}

// An Xvfb server for a test suite: started with -displayfd, so it takes the first free display number
// and tells us which, and stopped (by its pid) at the end. `screen` is Xvfb's WxHxDEPTH.
class XServer {
public:
    // Empty `error` and a display on success.
    explicit XServer(const std::string& screen = "320x240x24") {
        const std::string xvfb = findOnPath("Xvfb");
        if (xvfb.empty()) {
            error_ = "Xvfb is not installed (apt-get install xvfb; cmake/install-deps.sh lists it)";
            return;
        }
        int fds[2];
        if (::pipe(fds) != 0) {
            error_ = "pipe() failed";
            return;
        }
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
        const std::string fd = std::to_string(fds[1]);
        std::string args[] = {xvfb, "-displayfd", fd, "-screen", "0", screen, "-nolisten", "tcp"};
        char* argv[] = {args[0].data(), args[1].data(), args[2].data(), args[3].data(), args[4].data(),
                        args[5].data(), args[6].data(), args[7].data(), nullptr};
        const int spawned = posix_spawn(&pid_, xvfb.c_str(), &actions, nullptr, argv, environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(fds[1]);
        if (spawned != 0) {
            ::close(fds[0]);
            pid_ = 0;
            error_ = "could not start " + xvfb;
            return;
        }
        // Xvfb writes the display number and a newline once it accepts connections.
        std::string number;
        pollfd p{fds[0], POLLIN, 0};
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (number.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
            if (::poll(&p, 1, 200) <= 0) continue;
            char buffer[16];
            const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
            if (n <= 0) break;
            number.append(buffer, static_cast<std::size_t>(n));
        }
        ::close(fds[0]);
        if (number.find('\n') == std::string::npos) {
            error_ = "Xvfb did not report a display within 20 s";
            return;
        }
        display_ = ":" + number.substr(0, number.find('\n'));
    }
    ~XServer() {
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            int status = 0;
            ::waitpid(pid_, &status, 0);
        }
    }
    XServer(const XServer&) = delete;
    XServer& operator=(const XServer&) = delete;

    [[nodiscard]] const std::string& error() const { return error_; }
    [[nodiscard]] const std::string& display() const { return display_; }

private:
    pid_t pid_ = 0;
    std::string error_;
    std::string display_;
};

}  // namespace sf::test
