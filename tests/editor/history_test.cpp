#include "app/history.hpp"
#include "app/layers.hpp"

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/project.hpp>

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

namespace sf::editor {
namespace {

Component lathe(const std::string& name = "vase") {
    Component c = starterLathe(name);
    c.lathe.sampleLength = 0.25f;
    c.lathe.pointsPerRing = 8;
    return c;
}

Key keyOf(float frame, const Component& c) {
    Key k;
    k.frame = frame;
    k.inputs = inputsOf(c);
    return k;
}

TEST(Undo, AnAddIsOneStepAndUndoRemovesIt) {
    EditorSession session;
    EXPECT_FALSE(session.canUndo());
    Result<ComponentId> id = session.addComponent(lathe(), "Add lathe");
    ASSERT_TRUE(id.ok()) << id.error().message;
    EXPECT_EQ(session.document().size(), 1u);
    EXPECT_EQ(session.undoSteps(), 1u);
    EXPECT_EQ(session.undoLabel(), "Add lathe");
    EXPECT_TRUE(session.undo());
    EXPECT_EQ(session.document().size(), 0u);
    EXPECT_FALSE(session.undo());
    EXPECT_EQ(session.redoLabel(), "Add lathe");
    EXPECT_TRUE(session.redo());
    ASSERT_EQ(session.document().size(), 1u);
    EXPECT_EQ(session.document().components()[0].name, "vase");
    EXPECT_NE(session.document().find(*id), nullptr) << "redo brings the component back with its id";
    EXPECT_FALSE(session.redo());
}

TEST(Undo, DragOfASliderIsOneStep) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    ASSERT_TRUE(session.begin("Sample length").ok());
    for (int frame = 1; frame <= 30; ++frame) {
        Component c = *session.document().find(id);
        c.lathe.sampleLength = 0.25f + 0.01f * static_cast<float>(frame);
        ASSERT_TRUE(session.updateComponent(id, c).ok());
    }
    EXPECT_TRUE(session.editing());
    EXPECT_TRUE(session.commit());
    EXPECT_EQ(session.undoSteps(), 2u);
    EXPECT_EQ(session.undoLabel(), "Sample length");
    EXPECT_FLOAT_EQ(session.document().find(id)->lathe.sampleLength, 0.55f);
    EXPECT_TRUE(session.undo());
    EXPECT_FLOAT_EQ(session.document().find(id)->lathe.sampleLength, 0.25f)
        << "one undo undoes the whole drag";
}

TEST(Undo, ADragThatEndsWhereItStartedRecordsNothing) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    ASSERT_TRUE(session.begin("Points per ring").ok());
    Component c = *session.document().find(id);
    c.lathe.pointsPerRing = 20;
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    c.lathe.pointsPerRing = 8;
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    EXPECT_FALSE(session.commit());
    EXPECT_EQ(session.undoSteps(), 1u);
}

TEST(Undo, CancellingADragRestoresTheStartAndUndoInADragCancelsIt) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    ASSERT_TRUE(session.begin("Lean").ok());
    Component c = *session.document().find(id);
    c.lathe.lean = 0.7f;
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    session.cancel();
    EXPECT_FALSE(session.editing());
    EXPECT_EQ(session.document().find(id)->lathe.lean, 0.0f);

    ASSERT_TRUE(session.begin("Lean").ok());
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    EXPECT_TRUE(session.undo());
    EXPECT_FALSE(session.editing());
    EXPECT_EQ(session.document().find(id)->lathe.lean, 0.0f);
    EXPECT_EQ(session.document().size(), 1u) << "the undo cancelled the drag, not the add";
}

TEST(Undo, BeginTwiceIsRefusedAndRedoDuringAnEditDoesNothing) {
    EditorSession session;
    (void)session.addComponent(lathe());
    ASSERT_TRUE(session.undo());
    ASSERT_TRUE(session.begin("Drag").ok());
    Result<void> again = session.begin("Other");
    ASSERT_FALSE(again.ok());
    EXPECT_NE(again.error().message.find("Drag"), std::string::npos);
    EXPECT_FALSE(session.redo());
    EXPECT_FALSE(session.canRedo());
    session.cancel();
    EXPECT_TRUE(session.canRedo());
}

TEST(Undo, AStrokeIsOneStep) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    const Component before = *session.document().find(id);
    Polyline stroke{{{-3, 1}, {0, 2}, {3, 1}}, false};
    Result<Component> drawn = applyStroke(before, {Layer::Profile}, stroke);
    ASSERT_TRUE(drawn.ok()) << drawn.error().message;
    ASSERT_TRUE(session.updateComponent(id, *drawn, "Draw profile").ok());
    EXPECT_EQ(session.undoLabel(), "Draw profile");
    EXPECT_EQ(session.document().find(id)->lathe.profile, stroke);
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().find(id)->lathe.profile, before.lathe.profile);
}

TEST(Undo, KeysAddMoveAndDeleteAreStepsEach) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    const Component base = *session.document().find(id);
    ASSERT_TRUE(session.setKey(id, keyOf(1, base)).ok());
    Component bigger = base;
    bigger.lathe.profile.points[2].y = 1.5f;
    ASSERT_TRUE(session.setKey(id, keyOf(10, bigger)).ok());
    ASSERT_TRUE(session.moveKey(id, 10, 20).ok());
    ASSERT_TRUE(session.deleteKey(id, 1).ok());
    ASSERT_EQ(session.document().find(id)->track.keys.size(), 1u);
    EXPECT_EQ(session.document().find(id)->track.keys[0].frame, 20.0f);
    EXPECT_EQ(session.undoLabel(), "Delete key");

    ASSERT_TRUE(session.undo());
    ASSERT_EQ(session.document().find(id)->track.keys.size(), 2u);
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().find(id)->track.keys[1].frame, 10.0f) << "undo of the move";
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().find(id)->track.keys.size(), 1u);
}

TEST(Undo, BadKeyEditsAreRefusedWithAReasonAndRecordNothing) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    const Component base = *session.document().find(id);
    ASSERT_TRUE(session.setKey(id, keyOf(1, base)).ok());
    ASSERT_TRUE(session.setKey(id, keyOf(5, base)).ok());
    const std::size_t steps = session.undoSteps();

    Result<void> moved = session.moveKey(id, 1, 5);
    ASSERT_FALSE(moved.ok());
    EXPECT_NE(moved.error().message.find("already has a key at frame 5"), std::string::npos);
    EXPECT_FALSE(session.moveKey(id, 3, 4).ok()) << "no key at frame 3";
    EXPECT_FALSE(session.moveKey(id, 1, std::numeric_limits<float>::quiet_NaN()).ok());
    EXPECT_FALSE(session.deleteKey(id, 2).ok());
    EXPECT_FALSE(session.setKey(id, keyOf(std::numeric_limits<float>::infinity(), base)).ok());
    EXPECT_FALSE(session.setKey(999, keyOf(2, base)).ok());
    Key broken = keyOf(7, base);
    broken.inputs.lathe.pointsPerRing = 1;
    EXPECT_FALSE(session.setKey(id, broken).ok()) << "a key whose inputs cannot generate";
    EXPECT_EQ(session.undoSteps(), steps);
}

TEST(Undo, DeletionAndItsUndoRestoreTheComponentAndItsChildren) {
    EditorSession session;
    const ComponentId body = *session.addComponent(lathe("body"));
    Component arm = lathe("arm");
    arm.parent = body;
    const ComponentId armId = *session.addComponent(arm);
    ASSERT_TRUE(session.removeComponent(body).ok());
    EXPECT_EQ(session.document().find(body), nullptr);
    EXPECT_EQ(session.document().find(armId)->parent, kNoComponent) << "Document::remove re-parents";
    ASSERT_TRUE(session.undo());
    ASSERT_NE(session.document().find(body), nullptr);
    EXPECT_EQ(session.document().find(body)->name, "body");
    EXPECT_EQ(session.document().find(armId)->parent, body);
    EXPECT_EQ(session.document().components()[0].id, body) << "order is kept";
    EXPECT_FALSE(session.removeComponent(12345).ok());
}

TEST(Undo, DuplicateCopiesAndKeepsNamesWithinTheLimitAndValidUtf8) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    Result<ComponentId> copy = session.duplicateComponent(id);
    ASSERT_TRUE(copy.ok());
    EXPECT_EQ(session.document().find(*copy)->name, "vase copy");
    EXPECT_EQ(session.document().find(*copy)->lathe, session.document().find(id)->lathe);

    // 254 bytes of 'a' then a 2-byte character: trimming must not split it.
    Component longName = lathe(std::string(254, 'a') + "\xC3\xA9");
    const ComponentId longId = *session.addComponent(longName);
    const std::string name = session.document().find(*session.duplicateComponent(longId))->name;
    EXPECT_LE(name.size(), kMaxNameLength);
    EXPECT_EQ(name, std::string(251, 'a') + " copy");
    EXPECT_FALSE(session.duplicateComponent(999).ok());
}

TEST(Undo, AnEditCannotBreakAValidComponent) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    Component c = *session.document().find(id);
    c.lathe.sampleLength = std::numeric_limits<float>::quiet_NaN();
    Result<void> nan = session.updateComponent(id, c);
    ASSERT_FALSE(nan.ok());
    c = *session.document().find(id);
    c.transform.scale.x = 0.0f;
    EXPECT_FALSE(session.updateComponent(id, c).ok());
    c = *session.document().find(id);
    c.colour = {2, 0, 0};
    EXPECT_FALSE(session.updateComponent(id, c).ok());
    EXPECT_EQ(session.undoSteps(), 1u);
    EXPECT_EQ(session.document().find(id)->lathe.sampleLength, 0.25f);
    EXPECT_EQ(session.document().find(id)->transform.scale.x, 1.0f);
    EXPECT_FALSE(session.updateComponent(42, c).ok()) << "unknown id";
}

TEST(Undo, AComponentThatIsAlreadyInvalidMayStillBeEdited) {
    EditorSession session;
    Component empty;
    empty.name = "being drawn";
    const ComponentId id = *session.addComponent(empty);
    Component c = empty;
    c.lathe.profile.points = {{0, 1}};  // still invalid, but the artist is not done
    EXPECT_TRUE(session.updateComponent(id, c).ok());
}

TEST(Undo, ANewEditClearsRedo) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    Component c = *session.document().find(id);
    c.lathe.lean = 0.5f;
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    ASSERT_TRUE(session.undo());
    EXPECT_TRUE(session.canRedo());
    c.lathe.lean = 0.25f;
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    EXPECT_FALSE(session.canRedo());
    EXPECT_FALSE(session.redo());
    EXPECT_EQ(session.document().find(id)->lathe.lean, 0.25f);
}

TEST(Undo, AnEditThatChangesNothingIsNotAStep) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    ASSERT_TRUE(session.updateComponent(id, *session.document().find(id)).ok());
    EXPECT_EQ(session.undoSteps(), 1u);
}

TEST(Undo, KeepsAtLeastAHundredStepsAndForgetsTheOldestPastTheLimit) {
    EditorSession session(Document{}, HistoryLimits{150, std::size_t{64} << 20});
    const ComponentId id = *session.addComponent(lathe());
    for (int i = 1; i <= 200; ++i) {
        Component c = *session.document().find(id);
        c.lathe.lean = static_cast<float>(i) * 0.001f;
        ASSERT_TRUE(session.updateComponent(id, c).ok());
    }
    EXPECT_EQ(session.undoSteps(), 150u);
    int undone = 0;
    while (session.undo()) ++undone;
    EXPECT_EQ(undone, 150);
    EXPECT_FLOAT_EQ(session.document().find(id)->lathe.lean, 0.05f) << "the oldest 51 states were forgotten";
    int redone = 0;
    while (session.redo()) ++redone;
    EXPECT_EQ(redone, 150);
    EXPECT_FLOAT_EQ(session.document().find(id)->lathe.lean, 0.2f);
}

TEST(Undo, UnchangedComponentsAreSharedSoAStepCostsWhatItChanged) {
    EditorSession session;
    Component big = lathe("big");
    for (int i = 0; i < 20000; ++i)
        big.lathe.profile.points.push_back({static_cast<float>(i) * 0.01f + 2.0f, 1.0f});
    (void)session.addComponent(big);
    const ComponentId small = *session.addComponent(lathe("small"));
    const std::size_t before = session.heldBytes();
    for (int i = 1; i <= 100; ++i) {
        Component c = *session.document().find(small);
        c.lathe.lean = static_cast<float>(i) * 0.001f;
        ASSERT_TRUE(session.updateComponent(small, c).ok());
    }
    const std::size_t perStep = (session.heldBytes() - before) / 100;
    EXPECT_LT(perStep, approximateBytes(big) / 20) << "the big component must not be copied per step";
    EXPECT_GE(perStep, approximateBytes(*session.document().find(small)));
}

TEST(Undo, AByteCapForgetsOldStepsButNeverTheCurrentState) {
    Component big = lathe("big");
    for (int i = 0; i < 5000; ++i)
        big.lathe.profile.points.push_back({static_cast<float>(i) * 0.01f + 2.0f, 1.0f});
    const std::size_t one = approximateBytes(big);
    EditorSession session(Document{}, HistoryLimits{1000, 3 * one});
    const ComponentId id = *session.addComponent(big);
    for (int i = 1; i <= 10; ++i) {
        Component c = *session.document().find(id);
        c.lathe.lean = static_cast<float>(i) * 0.01f;
        ASSERT_TRUE(session.updateComponent(id, c).ok());
        EXPECT_LE(session.heldBytes(), 3 * one + 1024);
    }
    EXPECT_LE(session.undoSteps(), 3u);
    EXPECT_GE(session.undoSteps(), 1u);
    EditorSession tiny(Document{}, HistoryLimits{1000, 1});
    (void)tiny.addComponent(big);
    EXPECT_EQ(tiny.document().size(), 1u) << "the current state stays, however large";
}

TEST(Undo, ParentSwapsAndTimelinesUndo) {
    EditorSession session;
    const ComponentId a = *session.addComponent(lathe("a"));
    const ComponentId b = *session.addComponent(lathe("b"));
    ASSERT_TRUE(session.setParent(b, a).ok());
    ASSERT_TRUE(session.setParent(b, kNoComponent).ok());
    ASSERT_TRUE(session.setParent(a, b).ok());  // now a is b's child: undo must pass through a swap
    EXPECT_FALSE(session.setParent(b, a).ok()) << "a cycle";
    ASSERT_TRUE(session.undo());
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().find(b)->parent, a);
    EXPECT_EQ(session.document().find(a)->parent, kNoComponent);
    ASSERT_TRUE(session.redo());
    ASSERT_TRUE(session.redo());
    EXPECT_EQ(session.document().find(a)->parent, b);

    Timeline t;
    t.endFrame = 96;
    ASSERT_TRUE(session.setTimeline(t).ok());
    Timeline bad;
    bad.framesPerSecond = -1;
    EXPECT_FALSE(session.setTimeline(bad).ok());
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().timeline().endFrame, 48);
}

TEST(Undo, SwappingParentAndChildInOneStepUndoesThroughARebuild) {
    // Restoring a -> b over b -> a one component at a time passes through a cycle, which the Document
    // refuses; the session must rebuild instead.
    EditorSession session;
    const ComponentId a = *session.addComponent(lathe("a"));
    const ComponentId b = *session.addComponent(lathe("b"));
    ASSERT_TRUE(session.setParent(a, b).ok());
    ASSERT_TRUE(session.begin("Swap").ok());
    ASSERT_TRUE(session.setParent(a, kNoComponent).ok());
    ASSERT_TRUE(session.setParent(b, a).ok());
    ASSERT_TRUE(session.commit());
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().find(a)->parent, b);
    EXPECT_EQ(session.document().find(b)->parent, kNoComponent);
    ASSERT_TRUE(session.redo());
    EXPECT_EQ(session.document().find(a)->parent, kNoComponent);
    EXPECT_EQ(session.document().find(b)->parent, a);
    const ComponentId c = *session.addComponent(lathe("c"));
    EXPECT_GT(c, b) << "ids after a rebuild do not collide with existing ones";
}

TEST(Undo, RevisionsKeepIncreasingThroughAnInPlaceUndo) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    Component c = *session.document().find(id);
    c.lathe.lean = 0.3f;
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    const std::uint64_t revision = session.document().find(id)->revision;
    const std::uint64_t changes = session.changeCount();
    ASSERT_TRUE(session.undo());
    EXPECT_GT(session.document().find(id)->revision, revision);
    EXPECT_GT(session.changeCount(), changes);
}

TEST(Dirty, KnowsWhenUndoReturnsToTheSavedState) {
    EditorSession session;
    EXPECT_FALSE(session.dirty());
    const ComponentId id = *session.addComponent(lathe());
    EXPECT_TRUE(session.dirty());
    session.markSaved();
    EXPECT_FALSE(session.dirty());
    Component c = *session.document().find(id);
    c.lathe.lean = 0.5f;
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    EXPECT_TRUE(session.dirty());
    ASSERT_TRUE(session.undo());
    EXPECT_FALSE(session.dirty()) << "back at the saved state";
    ASSERT_TRUE(session.undo());
    EXPECT_TRUE(session.dirty()) << "before the saved state";
    ASSERT_TRUE(session.redo());
    EXPECT_FALSE(session.dirty());
}

TEST(Dirty, AnOpenEditThatChangedSomethingIsDirty) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    session.markSaved();
    ASSERT_TRUE(session.begin("Drag").ok());
    EXPECT_FALSE(session.dirty());
    Component c = *session.document().find(id);
    c.lathe.lean = 0.5f;
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    EXPECT_TRUE(session.dirty());
    session.cancel();
    EXPECT_FALSE(session.dirty());
}

TEST(Dirty, ASavedStateOnAClearedRedoBranchIsDirtyForEver) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    Component c = *session.document().find(id);
    c.lathe.lean = 0.5f;
    ASSERT_TRUE(session.updateComponent(id, c).ok());
    session.markSaved();
    ASSERT_TRUE(session.undo());
    c.lathe.lean = 0.25f;
    ASSERT_TRUE(session.updateComponent(id, c).ok());  // the saved state is gone from the history
    EXPECT_TRUE(session.dirty());
    ASSERT_TRUE(session.undo());
    EXPECT_TRUE(session.dirty());
}

TEST(Dirty, ForgettingTheSavedStateKeepsItDirty) {
    EditorSession session(Document{}, HistoryLimits{3, std::size_t{1} << 30});
    const ComponentId id = *session.addComponent(lathe());
    session.markSaved();
    for (int i = 1; i <= 5; ++i) {
        Component c = *session.document().find(id);
        c.lathe.lean = static_cast<float>(i) * 0.1f;
        ASSERT_TRUE(session.updateComponent(id, c).ok());
    }
    while (session.undo()) {
    }
    EXPECT_TRUE(session.dirty()) << "the saved state was dropped by the step limit";
}

TEST(Dirty, SaveWritesTheFileMarksItSavedAndRefusesDuringAnEdit) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("sf-history-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe());
    ASSERT_TRUE(session.begin("Drag").ok());
    EXPECT_FALSE(session.save(dir / "a.sketchform").ok());
    session.cancel();
    Result<void> saved = session.save(dir / "a.sketchform");
    ASSERT_TRUE(saved.ok()) << saved.error().message;
    EXPECT_FALSE(session.dirty());
    Result<Document> loaded = loadProject(dir / "a.sketchform");
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded->find(id)->lathe, session.document().find(id)->lathe);
    EXPECT_FALSE(session.save(dir / "missing-folder" / "a.sketchform").ok());
    EXPECT_FALSE(session.dirty());
    std::filesystem::remove_all(dir);
}

TEST(Open, AFileThatFailsToLoadSaysWhyAndAGoodOneOpensClean) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("sf-open-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    EditorSession current;
    (void)current.addComponent(lathe());
    ASSERT_TRUE(writeFileAtomically(dir / "broken.sketchform", "{\"format\": \"sketchform\", \"vers").ok());
    Result<EditorSession> broken = EditorSession::open(dir / "broken.sketchform");
    ASSERT_FALSE(broken.ok());
    EXPECT_NE(broken.error().message.find("broken.sketchform"), std::string::npos) << broken.error().message;
    EXPECT_FALSE(EditorSession::open(dir / "missing.sketchform").ok());
    EXPECT_EQ(current.document().size(), 1u) << "the current work is untouched";

    ASSERT_TRUE(current.save(dir / "good.sketchform").ok());
    Result<EditorSession> good = EditorSession::open(dir / "good.sketchform");
    ASSERT_TRUE(good.ok()) << good.error().message;
    EXPECT_EQ(good->document().size(), 1u);
    EXPECT_FALSE(good->dirty());
    EXPECT_FALSE(good->canUndo());
    Result<EditorSession> recovered =
        EditorSession::open(dir / "good.sketchform", EditorSession::OpenAs::Recovered);
    ASSERT_TRUE(recovered.ok());
    EXPECT_TRUE(recovered->dirty()) << "recovered work is in no saved file";
    std::filesystem::remove_all(dir);
}

TEST(Title, NamesTheFileAndMarksUnsavedChanges) {
    EXPECT_EQ(windowTitle("/home/a/crab.sketchform", false), "Sketchform - crab.sketchform");
    EXPECT_EQ(windowTitle("/home/a/crab.sketchform", true), "* Sketchform - crab.sketchform");
    EXPECT_EQ(windowTitle("", false), "Sketchform - untitled");
}

TEST(Undo, EveryFieldOfAComponentIsAnEditOfItsOwn) {
    // sameContent() lists Component's fields by hand; an edit of each must be recorded.
    EditorSession session;
    const ComponentId parent = *session.addComponent(lathe("parent"));
    const ComponentId id = *session.addComponent(lathe());
    auto edits = std::vector<void (*)(Component&)>{
        [](Component& c) { c.name = "renamed"; },
        [](Component& c) { c.lathe.lean = 0.1f; },
        [](Component& c) { c.sweep.sampleLength = 0.2f; },
        [](Component& c) { c.transform.translate.x = 1.0f; },
        [](Component& c) { c.colour.r = 0.1f; },
        [](Component& c) { c.visible = false; },
        [](Component& c) { c.track.constantTopology = true; },
        [](Component& c) { c.subdivision = 2; },
        [](Component& c) {
            c.kind = ComponentKind::Sweep;
            c.sweep = starterSweep().sweep;
        },
    };
    for (std::size_t i = 0; i < edits.size(); ++i) {
        Component c = *session.document().find(id);
        edits[i](c);
        const std::size_t steps = session.undoSteps();
        ASSERT_TRUE(session.updateComponent(id, c).ok()) << i;
        EXPECT_EQ(session.undoSteps(), steps + 1) << "edit " << i;
    }
    const std::size_t steps = session.undoSteps();
    ASSERT_TRUE(session.setParent(id, parent).ok());
    EXPECT_EQ(session.undoSteps(), steps + 1);
}

TEST(Undo, MirrorFieldsAreEditsOfTheirOwn) {
    // mirrorOf and mirrorAxis are in sameContent() too: a new axis alone is one undo step.
    EditorSession session;
    const ComponentId source = *session.addComponent(lathe("source"));
    Component m = lathe("mirror");
    m.mirrorOf = source;
    const ComponentId id = *session.addComponent(m);
    for (std::uint8_t axis : {std::uint8_t{1}, std::uint8_t{2}}) {
        Component c = *session.document().find(id);
        c.mirrorAxis = axis;
        const std::size_t steps = session.undoSteps();
        ASSERT_TRUE(session.updateComponent(id, c).ok());
        EXPECT_EQ(session.undoSteps(), steps + 1) << int{axis};
    }
    Component detached = *session.document().find(id);
    detached.mirrorOf = kNoComponent;
    const std::size_t steps = session.undoSteps();
    ASSERT_TRUE(session.updateComponent(id, detached).ok());
    EXPECT_EQ(session.undoSteps(), steps + 1);
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().find(id)->mirrorOf, source);
    EXPECT_EQ(session.document().find(id)->mirrorAxis, 2);
}

}  // namespace
}  // namespace sf::editor
