#include "app/autosave.hpp"
#include "app/layers.hpp"

#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/project.hpp>

#include "editor/temp_dir.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

namespace sf::editor {
namespace {

using test::TempDir;

using namespace std::chrono_literals;

const AutosaveClock::time_point t0{};

// A pid that is not running: the tests say which pids are alive.
constexpr std::int64_t kCrashedPid = 900001;
constexpr std::int64_t kOtherPid = 900002;
const ProcessAlive noneAlive = [](std::int64_t) { return false; };

Autosaver makeSaver(const std::filesystem::path& dir, std::int64_t pid = kCrashedPid) {
    Result<Autosaver> saver = Autosaver::create(dir, AutosaveOptions{2min}, t0, pid);
    EXPECT_TRUE(saver.ok()) << (saver.ok() ? "" : saver.error().message);
    return std::move(saver).value();
}

void edit(EditorSession& session) {
    (void)session.addComponent(starterLathe());
}

TEST(Autosave, CreateMakesTheFolderAndTheRunningMarker) {
    TempDir dir("autosave", false);
    Autosaver saver = makeSaver(dir.path() / "deep" / "recovery");
    EXPECT_TRUE(std::filesystem::exists(saver.markerFile()));
    EXPECT_EQ(saver.markerFile().filename(), "session-900001.running");
    EXPECT_EQ(*readFile(saver.markerFile(), 1024), "pid 900001\n");
    EXPECT_FALSE(Autosaver::create(dir.path(), AutosaveOptions{0s}, t0, 1).ok()) << "a zero interval";
}

TEST(Autosave, CreateFailsWithAReasonWhenTheFolderCannotBeMade) {
    TempDir dir("autosave", false);
    ASSERT_TRUE(writeFileAtomically(dir.path().string() + "-file", "x").ok());
    Result<Autosaver> saver = Autosaver::create(dir.path().string() + "-file/recovery", {}, t0, 1);
    ASSERT_FALSE(saver.ok());
    EXPECT_NE(saver.error().message.find("recovery folder"), std::string::npos);
    std::filesystem::remove(dir.path().string() + "-file");
}

TEST(Autosave, SavesEveryIntervalOnlyWhenThereAreNewUnsavedChanges) {
    TempDir dir("autosave", false);
    Autosaver saver = makeSaver(dir.path());
    EditorSession session;
    EXPECT_FALSE(*saver.poll(session, t0 + 10min)) << "nothing unsaved";
    edit(session);
    EXPECT_FALSE(*saver.poll(session, t0 + 1min)) << "not due yet";
    EXPECT_FALSE(std::filesystem::exists(saver.autosaveFile()));
    EXPECT_TRUE(*saver.poll(session, t0 + 2min));
    EXPECT_TRUE(std::filesystem::exists(saver.autosaveFile()));
    EXPECT_FALSE(*saver.poll(session, t0 + 10min)) << "nothing new since the last autosave";
    edit(session);
    EXPECT_FALSE(*saver.poll(session, t0 + 2min + 1s)) << "an interval since the last one";
    EXPECT_TRUE(*saver.poll(session, t0 + 4min));
    Result<Document> saved = loadProject(saver.autosaveFile());
    ASSERT_TRUE(saved.ok()) << saved.error().message;
    EXPECT_EQ(saved->size(), 2u) << "the autosave has the latest state";
}

TEST(Autosave, SavingTheDocumentRemovesTheStaleAutosave) {
    TempDir dir("autosave", false);
    Autosaver saver = makeSaver(dir.path());
    EditorSession session;
    edit(session);
    ASSERT_TRUE(saver.saveNow(session).ok());
    ASSERT_TRUE(std::filesystem::exists(saver.autosaveFile()));
    session.markSaved();
    EXPECT_FALSE(*saver.poll(session, t0 + 1s));
    EXPECT_FALSE(std::filesystem::exists(saver.autosaveFile()));
}

TEST(Autosave, AFailedAutosaveSaysWhyAndRetriesAnIntervalLater) {
    TempDir dir("autosave", false);
    Autosaver saver = makeSaver(dir.path());
    EditorSession session;
    Component broken;  // an empty lathe: it does not validate, so saveProject refuses it
    broken.name = "broken";
    (void)session.addComponent(broken);
    Result<bool> first = saver.poll(session, t0 + 2min);
    ASSERT_FALSE(first.ok());
    EXPECT_NE(first.error().message.find("autosave failed"), std::string::npos);
    EXPECT_FALSE(*saver.poll(session, t0 + 3min)) << "no retry every frame";
}

TEST(Recovery, AFinishedSessionLeavesNothingToRecover) {
    TempDir dir("autosave", false);
    Autosaver saver = makeSaver(dir.path());
    EditorSession session;
    edit(session);
    ASSERT_TRUE(saver.saveNow(session).ok());
    ASSERT_TRUE(saver.saveNow(session).ok());  // makes a .bak too
    ASSERT_TRUE(saver.finish(false).ok());
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
    Result<RecoveryScan> scan = scanRecovery(dir.path(), kOtherPid, noneAlive);
    ASSERT_TRUE(scan.ok());
    EXPECT_TRUE(scan->crashed.empty());
    EXPECT_EQ(scan->newest(), nullptr);
}

TEST(Recovery, ACrashedSessionIsFoundAndItsAutosaveOffered) {
    TempDir dir("autosave", false);
    {
        Autosaver saver = makeSaver(dir.path());
        ASSERT_TRUE(saver.setDocumentPath("/work/crab.sketchform").ok());
        EditorSession session;
        edit(session);
        ASSERT_TRUE(saver.saveNow(session).ok());
        // No finish(): the process "crashed".
    }
    Result<RecoveryScan> scan = scanRecovery(dir.path(), kOtherPid, noneAlive);
    ASSERT_TRUE(scan.ok());
    ASSERT_EQ(scan->crashed.size(), 1u);
    const CrashedSession* newest = scan->newest();
    ASSERT_NE(newest, nullptr);
    EXPECT_EQ(newest->pid, kCrashedPid);
    EXPECT_EQ(newest->document, "/work/crab.sketchform");
    Result<Document> restored = loadProject(newest->autosave);
    ASSERT_TRUE(restored.ok());
    EXPECT_EQ(restored->size(), 1u);

    ASSERT_TRUE(forgetCrashedSession(*newest).ok());
    EXPECT_TRUE(scanRecovery(dir.path(), kOtherPid, noneAlive)->crashed.empty());
}

TEST(Recovery, LiveSessionsAndOurOwnAreNotCrashes) {
    TempDir dir("autosave", false);
    Autosaver mine = makeSaver(dir.path(), kOtherPid);
    Autosaver theirs = makeSaver(dir.path(), kCrashedPid);
    EXPECT_TRUE(scanRecovery(dir.path(), kOtherPid, [](std::int64_t pid) {
                    return pid == kCrashedPid;
                })->crashed.empty());
    EXPECT_EQ(scanRecovery(dir.path(), kOtherPid, noneAlive)->crashed.size(), 1u);
    EXPECT_TRUE(processAlive(::getpid()));
    EXPECT_FALSE(processAlive(0));
}

TEST(Recovery, OffersTheNewestAutosaveFirst) {
    TempDir dir("autosave", false);
    EditorSession one;
    edit(one);
    EditorSession two;
    edit(two);
    edit(two);
    Autosaver older = makeSaver(dir.path(), 900010);
    ASSERT_TRUE(older.saveNow(one).ok());
    Autosaver never = makeSaver(dir.path(), 900011);  // crashed before its first autosave
    Autosaver newer = makeSaver(dir.path(), 900012);
    ASSERT_TRUE(newer.saveNow(two).ok());
    std::filesystem::last_write_time(older.autosaveFile(),
                                     std::filesystem::last_write_time(newer.autosaveFile()) - 1h);
    Result<RecoveryScan> scan = scanRecovery(dir.path(), kOtherPid, noneAlive);
    ASSERT_TRUE(scan.ok());
    ASSERT_EQ(scan->crashed.size(), 3u);
    EXPECT_EQ(scan->newest()->pid, 900012);
    EXPECT_EQ(scan->crashed[1].pid, 900010);
    EXPECT_TRUE(scan->crashed[2].autosave.empty());
}

TEST(Recovery, StrangeFilesInTheFolderAreIgnoredAndAMissingFolderIsEmpty) {
    TempDir dir("autosave", false);
    std::filesystem::create_directories(dir.path());
    for (const char* name : {"session-.running", "session-abc.running", "session--5.running", "notes.txt",
                             "session-12x.running"}) {
        ASSERT_TRUE(writeFileAtomically(dir.path() / name, "junk").ok());
    }
    Result<RecoveryScan> scan = scanRecovery(dir.path(), kOtherPid, noneAlive);
    ASSERT_TRUE(scan.ok());
    EXPECT_TRUE(scan->crashed.empty());
    EXPECT_TRUE(scanRecovery(dir.path() / "nope", kOtherPid, noneAlive)->crashed.empty());
}

TEST(Signals, SigtermOnlySetsAFlagForTheMainLoop) {
    Result<ShutdownSignals> signals = ShutdownSignals::install();
    ASSERT_TRUE(signals.ok()) << signals.error().message;
    EXPECT_FALSE(ShutdownSignals::install().ok()) << "one at a time";
    EXPECT_EQ(ShutdownSignals::requested(), 0);
    ASSERT_EQ(std::raise(SIGTERM), 0);
    EXPECT_EQ(ShutdownSignals::requested(), SIGTERM) << "we are still alive and the flag is set";
    ShutdownSignals::clear();
    ASSERT_EQ(std::raise(SIGINT), 0);
    EXPECT_EQ(ShutdownSignals::requested(), SIGINT);
    ShutdownSignals::clear();
}

TEST(Signals, ASecondSignalWhileTheFirstIsPendingKills) {
    EXPECT_EXIT(
        {
            Result<ShutdownSignals> signals = ShutdownSignals::install();
            if (!signals.ok()) std::_Exit(3);
            std::raise(SIGTERM);
            std::raise(SIGTERM);
            std::_Exit(0);
        },
        testing::KilledBySignal(SIGTERM), "");
}

void previousHandler(int) {}

TEST(Signals, UninstallingRestoresThePreviousHandlers) {
    struct sigaction mine {};
    mine.sa_handler = previousHandler;
    struct sigaction original {};
    ASSERT_EQ(::sigaction(SIGTERM, &mine, &original), 0);
    {
        Result<ShutdownSignals> signals = ShutdownSignals::install();
        ASSERT_TRUE(signals.ok());
        struct sigaction during {};
        ASSERT_EQ(::sigaction(SIGTERM, nullptr, &during), 0);
        EXPECT_NE(during.sa_handler, previousHandler);
    }
    struct sigaction now {};
    ASSERT_EQ(::sigaction(SIGTERM, &original, &now), 0);
    EXPECT_EQ(now.sa_handler, previousHandler);
    Result<ShutdownSignals> again = ShutdownSignals::install();
    EXPECT_TRUE(again.ok()) << "installable again after the first was destroyed";
}

TEST(Signals, SignalQuitWritesARecoveryAutosaveThatTheNextStartOffers) {
    // The main loop's handling of a signal, as the window will do it, end to end.
    TempDir dir("autosave", false);
    Autosaver saver = makeSaver(dir.path());
    EditorSession session;
    edit(session);
    Result<ShutdownSignals> signals = ShutdownSignals::install();
    ASSERT_TRUE(signals.ok());
    ASSERT_EQ(std::raise(SIGTERM), 0);
    ASSERT_NE(ShutdownSignals::requested(), 0);
    const QuitStep step = decideQuit(QuitReason::Signal, session.dirty());
    ASSERT_EQ(step, QuitStep::AutosaveAndExit);
    ASSERT_TRUE(saver.saveNow(session).ok());
    ASSERT_TRUE(saver.finish(true).ok());
    ShutdownSignals::clear();
    Result<RecoveryScan> scan = scanRecovery(dir.path(), kOtherPid, noneAlive);
    ASSERT_TRUE(scan.ok());
    ASSERT_NE(scan->newest(), nullptr);
    EXPECT_EQ(loadProject(scan->newest()->autosave)->size(), 1u);
}

TEST(Quit, AsksOnlyWhenThereAreUnsavedChanges) {
    EXPECT_EQ(decideQuit(QuitReason::UserRequest, false), QuitStep::Exit);
    EXPECT_EQ(decideQuit(QuitReason::UserRequest, true), QuitStep::Ask);
    EXPECT_EQ(decideQuit(QuitReason::Signal, false), QuitStep::Exit);
    EXPECT_EQ(decideQuit(QuitReason::Signal, true), QuitStep::AutosaveAndExit)
        << "no one may be there to ask";
}

TEST(Quit, TheAnswerDecidesAndAFailedSaveKeepsTheEditorOpen) {
    EXPECT_EQ(answerQuit(QuitAnswer::Save), QuitStep::Save);
    EXPECT_EQ(answerQuit(QuitAnswer::Discard), QuitStep::Exit);
    EXPECT_EQ(answerQuit(QuitAnswer::Cancel), QuitStep::StayOpen);
    EXPECT_EQ(afterSave(true), QuitStep::Exit);
    EXPECT_EQ(afterSave(false), QuitStep::StayOpen);
}

}  // namespace
}  // namespace sf::editor
