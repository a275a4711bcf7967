#include "app/autosave.hpp"

#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/project.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <string_view>
#include <system_error>
#include <utility>

#include <signal.h>
#include <unistd.h>

namespace sf::editor {
namespace {

constexpr std::string_view kMarkerPrefix = "session-";
constexpr std::string_view kMarkerSuffix = ".running";

std::filesystem::path markerPath(const std::filesystem::path& folder, std::int64_t pid) {
    return folder / (std::string(kMarkerPrefix) + std::to_string(pid) + std::string(kMarkerSuffix));
}

std::filesystem::path autosavePath(const std::filesystem::path& folder, std::int64_t pid) {
    return folder / ("autosave-" + std::to_string(pid) + ".sketchform");
}

Result<void> removeIfThere(const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    if (ec) return fail("cannot remove ", path.string(), ": ", ec.message());
    return {};
}

std::optional<std::int64_t> parsePid(std::string_view text) {
    std::int64_t pid = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), pid);
    if (ec != std::errc() || end != text.data() + text.size() || pid <= 0) return std::nullopt;
    return pid;
}

// Written by the handler, read by the main loop. sig_atomic_t is the only type the handler may write.
volatile std::sig_atomic_t g_signal = 0;
bool g_installed = false;
struct sigaction g_previousTerm {};
struct sigaction g_previousInt {};

extern "C" void onShutdownSignal(int signal) {
    if (g_signal != 0) {
        // Second signal while the first is still pending: the main loop is not getting to it, so die
        // as the default action would. signal() and raise() are async-signal-safe.
        std::signal(signal, SIG_DFL);
        std::raise(signal);
        return;
    }
    g_signal = signal;
}

}  // namespace

Result<Autosaver> Autosaver::create(std::filesystem::path folder, AutosaveOptions options,
                                    AutosaveClock::time_point now, std::int64_t pid) {
    if (options.interval <= AutosaveClock::duration::zero())
        return fail("the autosave interval must be positive");
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) return fail("cannot create the recovery folder ", folder.string(), ": ", ec.message());
    Autosaver saver;
    saver.pid_ = pid > 0 ? pid : static_cast<std::int64_t>(::getpid());
    saver.folder_ = std::move(folder);
    saver.marker_ = markerPath(saver.folder_, saver.pid_);
    saver.autosave_ = autosavePath(saver.folder_, saver.pid_);
    saver.options_ = options;
    saver.lastAttempt_ = now;
    Result<void> marked = saver.writeMarker();
    if (!marked) return marked.error();
    return saver;
}

Result<void> Autosaver::writeMarker() {
    std::string text = "pid " + std::to_string(pid_) + "\n";
    if (!document_.empty()) text += "file " + document_.string() + "\n";
    return writeFileAtomically(marker_, text);
}

Result<void> Autosaver::setDocumentPath(const std::filesystem::path& document) {
    document_ = document;
    return writeMarker();
}

Result<void> Autosaver::saveNow(const EditorSession& session) {
    Result<void> saved = saveProject(session.document(), autosave_);
    if (!saved) return fail("autosave failed: ", saved.error().message);
    savedChange_ = session.changeCount();
    return {};
}

Result<bool> Autosaver::poll(const EditorSession& session, AutosaveClock::time_point now) {
    if (!session.dirty()) {
        if (savedChange_) {
            savedChange_.reset();
            Result<void> removed = removeIfThere(autosave_);
            if (!removed) return removed.error();
        }
        return false;
    }
    if (savedChange_ == session.changeCount()) return false;
    if (now - lastAttempt_ < options_.interval) return false;
    lastAttempt_ = now;
    Result<void> saved = saveNow(session);
    if (!saved) return saved.error();
    return true;
}

Result<void> Autosaver::finish(bool keepRecovery) {
    if (keepRecovery) return {};
    std::filesystem::path backup = autosave_;
    backup += ".bak";
    for (const std::filesystem::path& path : {autosave_, backup, marker_}) {
        Result<void> removed = removeIfThere(path);
        if (!removed) return removed;
    }
    return {};
}

bool processAlive(std::int64_t pid) {
    if (pid <= 0) return false;
    // EPERM: it exists but belongs to someone else (still not ours to recover).
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

const CrashedSession* RecoveryScan::newest() const {
    return !crashed.empty() && !crashed.front().autosave.empty() ? &crashed.front() : nullptr;
}

Result<RecoveryScan> scanRecovery(const std::filesystem::path& folder, std::int64_t ownPid,
                                  const ProcessAlive& alive) {
    RecoveryScan scan;
    std::error_code ec;
    if (!std::filesystem::exists(folder, ec)) return scan;
    std::filesystem::directory_iterator it(folder, ec);
    if (ec) return fail("cannot list the recovery folder ", folder.string(), ": ", ec.message());
    for (const std::filesystem::directory_entry& entry : it) {
        const std::string name = entry.path().filename().string();
        if (!name.starts_with(kMarkerPrefix) || !name.ends_with(kMarkerSuffix)) continue;
        const std::string_view digits = std::string_view(name).substr(
            kMarkerPrefix.size(), name.size() - kMarkerPrefix.size() - kMarkerSuffix.size());
        const std::optional<std::int64_t> pid = parsePid(digits);
        if (!pid || *pid == ownPid || alive(*pid)) continue;
        CrashedSession crashed;
        crashed.pid = *pid;
        crashed.marker = entry.path();
        constexpr std::size_t kMaxMarkerBytes = 64 * 1024;
        Result<std::string> text = readFile(entry.path(), kMaxMarkerBytes);
        if (!text) continue;
        std::string_view rest = *text;
        while (!rest.empty()) {
            const std::size_t end = rest.find('\n');
            const std::string_view line = rest.substr(0, end);
            rest.remove_prefix(end == std::string_view::npos ? rest.size() : end + 1);
            if (line.starts_with("file ")) crashed.document = std::string(line.substr(5));
        }
        const std::filesystem::path autosave = autosavePath(folder, *pid);
        std::error_code timeError;
        const auto written = std::filesystem::last_write_time(autosave, timeError);
        if (!timeError) {
            crashed.autosave = autosave;
            crashed.written = written;
        }
        scan.crashed.push_back(std::move(crashed));
    }
    std::stable_sort(scan.crashed.begin(), scan.crashed.end(),
                     [](const CrashedSession& a, const CrashedSession& b) {
                         if (a.autosave.empty() != b.autosave.empty()) return b.autosave.empty();
                         if (a.written != b.written) return a.written > b.written;
                         return a.pid > b.pid;
                     });
    return scan;
}

Result<void> forgetCrashedSession(const CrashedSession& crashed) {
    if (!crashed.autosave.empty()) {
        Result<void> removed = removeIfThere(crashed.autosave);
        if (!removed) return removed;
        std::filesystem::path backup = crashed.autosave;
        backup += ".bak";
        removed = removeIfThere(backup);
        if (!removed) return removed;
    }
    return removeIfThere(crashed.marker);
}

Result<ShutdownSignals> ShutdownSignals::install() {
    if (g_installed) return fail("the shutdown signal handlers are already installed");
    struct sigaction action {};
    action.sa_handler = onShutdownSignal;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: a signal arriving during a save must not make its write() fail with EINTR.
    action.sa_flags = SA_RESTART;
    g_signal = 0;
    if (::sigaction(SIGTERM, &action, &g_previousTerm) != 0) {
        return fail("cannot install the SIGTERM handler: ", std::generic_category().message(errno));
    }
    if (::sigaction(SIGINT, &action, &g_previousInt) != 0) {
        const int error = errno;
        ::sigaction(SIGTERM, &g_previousTerm, nullptr);
        return fail("cannot install the SIGINT handler: ", std::generic_category().message(error));
    }
    g_installed = true;
    ShutdownSignals signals;
    signals.owner_ = true;
    return signals;
}

ShutdownSignals::ShutdownSignals(ShutdownSignals&& other) noexcept
    : owner_(std::exchange(other.owner_, false)) {}

ShutdownSignals::~ShutdownSignals() {
    if (!owner_) return;
    ::sigaction(SIGTERM, &g_previousTerm, nullptr);
    ::sigaction(SIGINT, &g_previousInt, nullptr);
    g_installed = false;
    g_signal = 0;
}

int ShutdownSignals::requested() {
    return static_cast<int>(g_signal);
}

void ShutdownSignals::clear() {
    g_signal = 0;
}

QuitStep decideQuit(QuitReason reason, bool unsavedChanges) {
    if (!unsavedChanges) return QuitStep::Exit;
    return reason == QuitReason::Signal ? QuitStep::AutosaveAndExit : QuitStep::Ask;
}

QuitStep answerQuit(QuitAnswer answer) {
    switch (answer) {
        case QuitAnswer::Save:
            return QuitStep::Save;
        case QuitAnswer::Discard:
            return QuitStep::Exit;
        case QuitAnswer::Cancel:
            return QuitStep::StayOpen;
    }
    return QuitStep::StayOpen;
}

QuitStep afterSave(bool saved) {
    return saved ? QuitStep::Exit : QuitStep::StayOpen;
}

}  // namespace sf::editor
