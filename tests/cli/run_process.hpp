// tests/cli/run_process.hpp: runs a built executable as a child process, the way a user's shell would,
// and captures its exit status and both output streams; plus a scratch directory per test.
#pragma once

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sf::test {

struct ProcessResult {
    bool exited = false;  // false: killed by a signal (an abort or a crash), which no case may do
    int exitCode = -1;
    std::string out;
    std::string err;
};

inline std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// A fresh, empty directory named after the running test, removed when the object goes. The process
// id and a counter keep two scratch directories of one test (runProcess makes its own) apart.
class ScratchDir {
public:
    ScratchDir() {
        static int serial = 0;
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("sketchform_cli_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                 std::to_string(::getpid()) + "_" + std::to_string(serial++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

// Runs `exe args...` with the working directory `cwd` (the test's own when empty). Output goes through
// files, not pipes, so a child that writes a lot cannot dead-lock against a parent that waits first.
inline ProcessResult runProcess(const std::string& exe, const std::vector<std::string>& args,
                                const std::filesystem::path& cwd = {}) {
    const ScratchDir capture;
    const std::string outPath = (capture.path() / "stdout").string();
    const std::string errPath = (capture.path() / "stderr").string();

    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const std::string& arg : args) {
        argv.push_back(const_cast<char*>(arg.c_str()));
    }
    argv.push_back(nullptr);

    ProcessResult result;
    const pid_t pid = ::fork();
    if (pid < 0) {
        ADD_FAILURE() << "fork failed";
        return result;
    }
    if (pid == 0) {
        // Only async-signal-safe calls between fork and exec.
        const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (out < 0 || err < 0 || ::dup2(out, STDOUT_FILENO) < 0 || ::dup2(err, STDERR_FILENO) < 0) {
            ::_exit(126);
        }
        if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) {
            ::_exit(126);
        }
        ::execv(exe.c_str(), argv.data());
        ::_exit(127);
    }
    int status = 0;
    pid_t waited = -1;
    do {
        waited = ::waitpid(pid, &status, 0);
    } while (waited < 0 && errno == EINTR);
    if (waited < 0) {
        ADD_FAILURE() << "waitpid failed";
        return result;
    }
    result.exited = WIFEXITED(status);
    result.exitCode = result.exited ? WEXITSTATUS(status) : -1;
    result.out = readText(outPath);
    result.err = readText(errPath);
    return result;
}

// Runs `exe args...` with extra environment settings ("NAME=value", e.g. SKETCHFORM_VALIDATION=1) on top
// of this process's environment, through /usr/bin/env as a shell would.
inline ProcessResult runProcessWithEnv(const std::string& exe, const std::vector<std::string>& env,
                                       const std::vector<std::string>& args) {
    std::vector<std::string> all = env;
    all.push_back(exe);
    all.insert(all.end(), args.begin(), args.end());
    return runProcess("/usr/bin/env", all);
}

// `exe args...` with the Vulkan validation layer on (SKETCHFORM_VALIDATION=1: any validation message
// fails the command) and any extra environment settings.
inline ProcessResult runValidated(const std::string& exe, const std::vector<std::string>& args,
                                  const std::vector<std::string>& env = {}) {
    std::vector<std::string> all = {"SKETCHFORM_VALIDATION=1"};
    all.insert(all.end(), env.begin(), env.end());
    return runProcessWithEnv(exe, all, args);
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace sf::test
