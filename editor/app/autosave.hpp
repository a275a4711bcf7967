// app/autosave.hpp: autosave to a recovery folder, crash detection and recovery at the next start,
// SIGTERM/SIGINT handling, and the quit decision (issue 5, "Never lose work").
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan. POSIX (Debian).
//
// The recovery folder (app/paths.hpp's recoveryDirectory, or any folder a test passes) holds, per
// running editor process <pid>:
//     session-<pid>.running      the marker: "pid <pid>" and, when known, "file <path of the document>"
//     autosave-<pid>.sketchform  the latest autosave (a project file, io/project.hpp), with its .bak
// A clean exit with nothing unsaved removes both. A marker whose process is no longer running means
// that session crashed or was killed (or ended by a signal with unsaved work, see below): the next start
// finds it with scanRecovery() and offers its autosave.
//
// At start-up: scanRecovery(folder, getpid()); if newest() is set, offer it ("Sketchform did not close
// cleanly; restore the work from <time>?"). Restore: EditorSession::open(newest()->autosave,
// OpenAs::Recovered), then forgetCrashedSession(); declining also forgets it (or keeps the file, if the
// window prefers to ask again next time). Then Autosaver::create for this session.
//
// How the window uses this, each frame:
//     autosaver.poll(session, AutosaveClock::now());  // saves when due; shows an error, if any, in the UI
//     if (ShutdownSignals::requested()) -> decideQuit(QuitReason::Signal, session.dirty())
// so a signal never does work inside its handler. Writing a project file needs malloc and stdio, which
// are not async-signal-safe, so the handler only stores the signal number in a sig_atomic_t and the
// main loop saves and exits (a self-pipe would add nothing but a way to wake a loop blocked in poll()).
// The window must therefore wake at least every few tenths of a second (GLFW's glfwWaitEventsTimeout,
// not glfwWaitEvents, which need not return on a signal). If the main loop is stuck, a second signal
// kills the process with the default action, as a user pressing Ctrl+C twice expects.
#pragma once

#include "app/history.hpp"

#include <sketchform/core/result.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sf::editor {

using AutosaveClock = std::chrono::steady_clock;

struct AutosaveOptions {
    AutosaveClock::duration interval = std::chrono::minutes(2);  // > 0
};

class Autosaver {
public:
    // Creates the folder if needed and writes this session's marker (atomically). `pid` names the files
    // (the process id by default; tests pass their own). `now` starts the first interval. Fails when the
    // folder or the marker cannot be written, or for an interval <= 0.
    [[nodiscard]] static Result<Autosaver> create(std::filesystem::path folder, AutosaveOptions options,
                                                  AutosaveClock::time_point now, std::int64_t pid = 0);

    // Records which file the session is editing (after open or save as), rewriting the marker so a
    // recovery can say where the work came from. Empty for an unsaved new document.
    Result<void> setDocumentPath(const std::filesystem::path& document);

    // Call often (each frame). Writes an autosave when the session has unsaved changes that are not
    // in the last autosave and `interval` has passed since the last autosave attempt (or since create).
    // Returns whether it wrote one; an error (disk full, a document that does not validate) is returned
    // once per attempt, and the next attempt is an interval later. When the session has no unsaved
    // changes (it was saved), the stale autosave is removed: the saved file has everything.
    Result<bool> poll(const EditorSession& session, AutosaveClock::time_point now);

    // Writes the autosave now, whatever the time (the signal path, and before anything risky).
    Result<void> saveNow(const EditorSession& session);

    // Ends the session. keepRecovery false (a clean quit with nothing unsaved, or the user chose to
    // discard): removes the marker and the autosave. true (quitting on a signal with unsaved work):
    // leaves both, so the next start offers the autosave as it would after a crash.
    Result<void> finish(bool keepRecovery);

    [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
    [[nodiscard]] const std::filesystem::path& autosaveFile() const { return autosave_; }
    [[nodiscard]] const std::filesystem::path& markerFile() const { return marker_; }

private:
    Autosaver() = default;
    Result<void> writeMarker();

    std::filesystem::path folder_;
    std::filesystem::path marker_;
    std::filesystem::path autosave_;
    std::filesystem::path document_;
    AutosaveOptions options_;
    AutosaveClock::time_point lastAttempt_;
    std::optional<std::uint64_t> savedChange_;  // session.changeCount() in the autosave on disk
    std::int64_t pid_ = 0;
};

// A session that did not end cleanly, found at start-up.
struct CrashedSession {
    std::int64_t pid = 0;
    std::filesystem::path marker;
    std::filesystem::path autosave;             // empty when it never autosaved (nothing to offer)
    std::filesystem::path document;             // the file it was editing, empty when unknown or new
    std::filesystem::file_time_type written{};  // of the autosave
};

struct RecoveryScan {
    std::vector<CrashedSession> crashed;  // newest autosave first; those without an autosave last
    // The newest autosave to offer, or null when none of them autosaved.
    [[nodiscard]] const CrashedSession* newest() const;
};

// True when a process with this id is running (kill(pid, 0)); tests pass their own.
using ProcessAlive = std::function<bool(std::int64_t pid)>;
[[nodiscard]] bool processAlive(std::int64_t pid);

// Lists the markers of sessions that are not running (not `ownPid`, and not alive), with their autosaves.
// A missing folder is an empty scan; unreadable or malformed markers are skipped (a marker that cannot
// be read says nothing about a crash). Fails only when the folder exists but cannot be listed.
[[nodiscard]] Result<RecoveryScan> scanRecovery(const std::filesystem::path& folder, std::int64_t ownPid,
                                                const ProcessAlive& alive = processAlive);

// After the user restored a crashed session's autosave (loaded it, so its content now lives in this
// session) or chose to throw it away: removes its marker, autosave and the autosave's .bak.
[[nodiscard]] Result<void> forgetCrashedSession(const CrashedSession& crashed);

// SIGTERM and SIGINT handlers that only record the signal (see the top of this file). At most one
// instance at a time; destroying it restores the handlers that were there before.
class ShutdownSignals {
public:
    [[nodiscard]] static Result<ShutdownSignals> install();
    ShutdownSignals(ShutdownSignals&& other) noexcept;
    ShutdownSignals& operator=(ShutdownSignals&&) = delete;
    ShutdownSignals(const ShutdownSignals&) = delete;
    ~ShutdownSignals();

    // The signal received (SIGTERM or SIGINT), or 0. Reading does not clear it.
    [[nodiscard]] static int requested();
    // Forgets a received signal (for tests, and for a window that handled it some other way).
    static void clear();

private:
    ShutdownSignals() = default;
    bool owner_ = false;
};

// The quit decision, as pure functions of the situation (the window shows the dialog and acts):
enum class QuitReason : std::uint8_t { UserRequest, Signal };
enum class QuitAnswer : std::uint8_t { Save, Discard, Cancel };
enum class QuitStep : std::uint8_t {
    Exit,             // exit now, Autosaver::finish(false)
    Ask,              // ask "Save changes before quitting?" with Save, Discard and Cancel
    Save,             // save (Save As when the document has no file yet), then afterSave()
    AutosaveAndExit,  // Autosaver::saveNow, then exit with finish(true): the next start offers it
    StayOpen,         // keep editing
};
// User request: Exit when nothing is unsaved, else Ask. Signal: no one may be there to answer, so
// Exit when nothing is unsaved, else AutosaveAndExit.
[[nodiscard]] QuitStep decideQuit(QuitReason reason, bool unsavedChanges);
// Save -> Save, Discard -> Exit, Cancel -> StayOpen.
[[nodiscard]] QuitStep answerQuit(QuitAnswer answer);
// After the Save step: Exit when it saved; StayOpen when it failed or the Save As dialog was
// cancelled (the window shows why), so a failed save never loses the work.
[[nodiscard]] QuitStep afterSave(bool saved);

}  // namespace sf::editor
