// The scene renderer's GPU vertex pass (SceneRendererInfo::gpuVertexPass) on lavapipe with validation and
// synchronisation validation on: it draws what the CPU path draws, frame after frame without waiting
// (the spare buffers), uploads only rings (and indices when faces change), dispatches nothing for an
// unchanged revision, and refuses what it cannot draw. Also the choice between the two paths.
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/eval/synthetic_scene.hpp>
#include <sketchform/generate/lathe.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/render/frustum.hpp>
#include <sketchform/render/ring_expander.hpp>
#include <sketchform/render/scene_renderer.hpp>

#include "render/golden.hpp"
#include "render/render_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace sf {
namespace {

class GpuVertexPassTest : public testing::SyncValidatedRenderTest {
protected:
    SceneRenderer renderer(bool gpu, UploadPath upload = UploadPath::Auto) {
        SceneRendererInfo info;
        info.gpuVertexPass = gpu;
        info.upload = upload;
        Result<SceneRenderer> r = SceneRenderer::create(context(), info);
        EXPECT_TRUE(r.ok()) << (r ? "" : r.error().message);
        return std::move(*r);
    }
    RenderTarget target(std::uint32_t width = 160, std::uint32_t height = 120) {
        Result<RenderTarget> t = RenderTarget::create(context(), {width, height, 4});
        EXPECT_TRUE(t.ok()) << (t ? "" : t.error().message);
        return std::move(*t);
    }
};

// What the editor and the CLI draw (editor/view/scene_view.cpp): every visible component with a mesh,
// from rings and faces when the Evaluator runs the GPU path.
std::vector<DrawItem> itemsOf(const Document& doc, const Evaluator& eval) {
    std::vector<DrawItem> items;
    const bool gpu = eval.vertexPass() == VertexPass::Gpu;
    for (const Component& c : doc.components()) {
        const Mesh* mesh = gpu ? eval.faces(c.id) : eval.mesh(c.id);
        const Placement* placed = eval.placement(c.id);
        if (!mesh || !placed || !placed->visible) continue;
        DrawItem item;
        item.id = c.id;
        item.mesh = mesh;
        item.rings = eval.rings(c.id);
        item.meshRevision = eval.meshRevision(c.id);
        item.world = placed->world;
        item.colour = placed->colour;
        items.push_back(item);
    }
    return items;
}

Camera framing(const std::vector<DrawItem>& items, float aspect) {
    Bounds all;
    for (const DrawItem& item : items) {
        const Bounds b =
            transformBounds(item.rings ? ringBounds(*item.rings) : computeBounds(*item.mesh), item.world);
        if (b.empty) continue;
        all.lo = all.empty ? b.lo : glm::min(all.lo, b.lo);
        all.hi = all.empty ? b.hi : glm::max(all.hi, b.hi);
        all.empty = false;
    }
    Camera camera;
    camera.frameAll(all, aspect);
    return camera;
}

// "The same to the eye": the golden-image rule (a channel off by more than 12 counts, at most 0.5% of the
// pixels). Positions are bit-identical, so in practice the pictures are equal or a normal's last bit
// moves one pixel's shading by a level.
void expectSamePicture(const RgbaImage& gpu, const RgbaImage& cpu, const std::string& what) {
    ASSERT_EQ(gpu.pixels.size(), cpu.pixels.size()) << what;
    const testing::Difference d = testing::compare(gpu, cpu, 12);
    EXPECT_LE(d.differing, gpu.pixels.size() / 4 / 200)
        << what << ": largest channel difference " << d.maxChannel;
    EXPECT_LE(d.maxChannel, 12) << what;
}

TEST_F(GpuVertexPassTest, DrawsWhatTheCpuPathDrawsForEveryExampleAtSeveralFrames) {
    SceneRenderer cpuRenderer = renderer(false);
    SceneRenderer gpuRenderer = renderer(true);
    RenderTarget t = target();
    int pictures = 0;
    std::uint32_t expanded = 0;
    for (const auto& entry : std::filesystem::directory_iterator(SKETCHFORM_SOURCE_DIR "/assets")) {
        if (entry.path().extension() != ".sketchform") continue;
        Result<Document> doc = loadProject(entry.path());
        ASSERT_TRUE(doc.ok()) << doc.error().message;
        Evaluator cpu, gpu;
        gpu.setVertexPass(VertexPass::Gpu);
        const Timeline timeline = doc->timeline();
        std::optional<Camera> camera;
        for (const float frame : {static_cast<float>(timeline.startFrame),
                                  0.5f * static_cast<float>(timeline.startFrame + timeline.endFrame) + 0.25f,
                                  static_cast<float>(timeline.endFrame)}) {
            cpu.evaluate(*doc, frame);
            gpu.evaluate(*doc, frame);
            const std::vector<DrawItem> cpuItems = itemsOf(*doc, cpu);
            const std::vector<DrawItem> gpuItems = itemsOf(*doc, gpu);
            ASSERT_EQ(cpuItems.size(), gpuItems.size());
            if (!camera) camera = framing(cpuItems, 160.0f / 120.0f);
            Result<RenderStats> a = cpuRenderer.render(t, *camera, cpuItems);
            ASSERT_TRUE(a.ok()) << a.error().message;
            Result<RgbaImage> fromCpu = t.readback();
            ASSERT_TRUE(fromCpu.ok()) << fromCpu.error().message;
            Result<RenderStats> b = gpuRenderer.render(t, *camera, gpuItems);
            ASSERT_TRUE(b.ok()) << b.error().message;
            EXPECT_EQ(b->meshesUploaded, 0u) << "the GPU path uploads no vertices";
            EXPECT_EQ(b->draws, a->draws);
            EXPECT_EQ(b->triangles, a->triangles);
            expanded += b->meshesExpanded;
            Result<RgbaImage> fromGpu = t.readback();
            ASSERT_TRUE(fromGpu.ok()) << fromGpu.error().message;
            expectSamePicture(*fromGpu, *fromCpu,
                              entry.path().filename().string() + " frame " + std::to_string(frame));
            ++pictures;
        }
    }
    EXPECT_GE(pictures, 30) << "every example, three frames each";
    EXPECT_GT(expanded, 100u);
}

// Frames drawn back to back with no readback between: each frame rewrites every component while the
// previous frame may still be drawing, so the GPU path must take each component's spare buffer. The last
// picture must be the CPU path's picture of the same frame.
TEST_F(GpuVertexPassTest, FramesInFlightNeverShareABufferAndTheLastPictureMatches) {
    SyntheticSceneInfo info;
    info.components = 4;
    info.profilePoints = 40;
    info.pointsPerRing = 24;
    info.offsets = true;  // the general shading path, not only coaxial circles
    const Document doc = syntheticScene(info);
    Evaluator cpu, gpu;
    gpu.setVertexPass(VertexPass::Gpu);
    SceneRenderer cpuRenderer = renderer(false);
    SceneRenderer gpuRenderer = renderer(true);
    RenderTarget t = target();
    cpu.evaluate(doc, 0.0f);
    const Camera camera = framing(itemsOf(doc, cpu), 160.0f / 120.0f);

    std::uint32_t spares = 0;
    std::uint64_t indexBytesAfterFirst = 0;
    std::uint64_t ringBytes = 0;
    constexpr int kFrames = 6;
    for (int frame = 1; frame <= kFrames; ++frame) {
        gpu.evaluate(doc, static_cast<float>(frame));
        const std::vector<DrawItem> items = itemsOf(doc, gpu);
        ASSERT_EQ(items.size(), 4u);
        Result<RenderStats> s = gpuRenderer.render(t, camera, items);
        ASSERT_TRUE(s.ok()) << s.error().message;
        EXPECT_EQ(s->meshesExpanded, 4u) << "frame " << frame;
        EXPECT_EQ(s->meshesUploaded, 0u);
        spares += s->spareBuffersCreated;
        // Frame 1 fills the buffers, frame 2 the spares (each with its indices); then they alternate.
        if (frame > 2) indexBytesAfterFirst += s->meshBytesUploaded;
        std::uint64_t expectedRings = 0;
        for (const DrawItem& item : items) {
            expectedRings += item.rings->rings.size() * sizeof(RingFrame) +
                             item.rings->sections.points.size() * sizeof(glm::vec2);
        }
        EXPECT_GE(s->ringBytesUploaded, expectedRings);
        EXPECT_LE(s->ringBytesUploaded, expectedRings + items.size() * 2 * 256) << "rings and alignment only";
        ringBytes += s->ringBytesUploaded;
    }
    EXPECT_EQ(spares, 4u) << "one spare per component, made once and then alternated";
    EXPECT_EQ(indexBytesAfterFirst, 0u) << "the faces did not change, so no indices were uploaded again";
    EXPECT_EQ(doc.timeline().startFrame, 1) << "frames 1..6 animate";
    Result<RgbaImage> fromGpu = t.readback();
    ASSERT_TRUE(fromGpu.ok()) << fromGpu.error().message;

    cpu.evaluate(doc, static_cast<float>(kFrames));
    Result<RenderStats> c = cpuRenderer.render(t, camera, itemsOf(doc, cpu));
    ASSERT_TRUE(c.ok()) << c.error().message;
    Result<RgbaImage> fromCpu = t.readback();
    ASSERT_TRUE(fromCpu.ok()) << fromCpu.error().message;
    expectSamePicture(*fromGpu, *fromCpu, "frame 6 after five frames in flight");
    // The CPU renderer drew once (no spares) from buffers of the same sizes.
    EXPECT_EQ(gpuRenderer.gpuMeshBytes(), 2 * cpuRenderer.gpuMeshBytes()) << "a buffer and a spare each";
    EXPECT_GT(ringBytes, 0u);
}

TEST_F(GpuVertexPassTest, AnUnchangedRevisionDispatchesNothing) {
    SyntheticSceneInfo info;
    info.components = 3;
    info.animated = 1;  // the first component moves, the other two hold still
    const Document doc = syntheticScene(info);
    Evaluator gpu;
    gpu.setVertexPass(VertexPass::Gpu);
    SceneRenderer r = renderer(true);
    RenderTarget t = target();
    gpu.evaluate(doc, static_cast<float>(doc.timeline().startFrame));
    const Camera camera = framing(itemsOf(doc, gpu), 160.0f / 120.0f);  // from the rings' bounds
    Result<RenderStats> first = r.render(t, camera, itemsOf(doc, gpu));
    ASSERT_TRUE(first.ok()) << first.error().message;
    EXPECT_EQ(first->meshesExpanded, 3u);

    Result<RenderStats> same = r.render(t, camera, itemsOf(doc, gpu));
    ASSERT_TRUE(same.ok()) << same.error().message;
    EXPECT_EQ(same->meshesExpanded, 0u);
    EXPECT_EQ(same->meshesUnchanged, 3u);
    EXPECT_EQ(same->ringBytesUploaded, 0u);
    EXPECT_EQ(same->bytesUploaded, 0u);

    const FrameStats evaluated = gpu.evaluate(doc, static_cast<float>(doc.timeline().startFrame + 1));
    EXPECT_EQ(evaluated.regenerated, 1u);
    Result<RenderStats> moved = r.render(t, camera, itemsOf(doc, gpu));
    ASSERT_TRUE(moved.ok()) << moved.error().message;
    EXPECT_EQ(moved->meshesExpanded, 1u) << "only the component whose inputs changed";
    EXPECT_EQ(moved->meshesUnchanged, 2u);
    context().waitIdle();
    const std::vector<double> times = r.takeDispatchTimes();
    EXPECT_EQ(times.size(), 2u) << "one timed batch per frame that dispatched";
    for (const double ms : times) {
        EXPECT_GT(ms, 0.0) << "the second stamp comes after the first";
        EXPECT_LT(ms, 10'000.0);
    }
    EXPECT_TRUE(r.takeDispatchTimes().empty()) << "taken once";
}

// The target, at its size: the 21-lathe synthetic scene (200 x 64, all animated) uploads at
// most a twentieth of the CPU path's bytes per frame.
TEST_F(GpuVertexPassTest, UploadsATwentiethOfTheCpuPathsBytesOnTheSyntheticScene) {
    const Document doc = syntheticScene({});
    Evaluator cpu, gpu;
    gpu.setVertexPass(VertexPass::Gpu);
    SceneRenderer cpuRenderer = renderer(false);
    SceneRenderer gpuRenderer = renderer(true);
    RenderTarget t = target(64, 48);
    cpu.evaluate(doc, 0.0f);
    gpu.evaluate(doc, 0.0f);
    const Camera camera = framing(itemsOf(doc, cpu), 64.0f / 48.0f);
    ASSERT_TRUE(cpuRenderer.render(t, camera, itemsOf(doc, cpu)).ok());
    ASSERT_TRUE(gpuRenderer.render(t, camera, itemsOf(doc, gpu)).ok());
    cpu.evaluate(doc, static_cast<float>(doc.timeline().startFrame + 1));
    gpu.evaluate(doc, static_cast<float>(doc.timeline().startFrame + 1));
    Result<RenderStats> a = cpuRenderer.render(t, camera, itemsOf(doc, cpu));
    Result<RenderStats> b = gpuRenderer.render(t, camera, itemsOf(doc, gpu));
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->meshesUploaded, 21u);
    EXPECT_EQ(b->meshesExpanded, 21u);
    // The CPU path rewrites the vertex streams (positions and normals, 24 bytes a vertex); the faces,
    // unchanged, are not written again.
    EXPECT_EQ(a->bytesUploaded, 21u * 200u * 64u * 24u);
    EXPECT_LE(b->bytesUploaded * 20, a->bytesUploaded)
        << b->bytesUploaded << " bytes against the CPU path's " << a->bytesUploaded;
    EXPECT_EQ(b->bytesUploaded, b->ringBytesUploaded);
}

// Staging (a discrete GPU's way): the indices go through the staging buffer, the vertices still do not.
TEST_F(GpuVertexPassTest, StagedIndicesDrawTheSamePicture) {
    SyntheticSceneInfo info;
    info.components = 2;
    info.profilePoints = 30;
    info.pointsPerRing = 16;
    const Document doc = syntheticScene(info);
    Evaluator cpu, gpu;
    gpu.setVertexPass(VertexPass::Gpu);
    SceneRenderer cpuRenderer = renderer(false);
    SceneRenderer gpuRenderer = renderer(true, UploadPath::Staging);
    RenderTarget t = target();
    cpu.evaluate(doc, 3.0f);
    gpu.evaluate(doc, 3.0f);
    const Camera camera = framing(itemsOf(doc, cpu), 160.0f / 120.0f);
    Result<RenderStats> s = gpuRenderer.render(t, camera, itemsOf(doc, gpu));
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_GT(s->stagingBytes, 0u);
    EXPECT_EQ(s->meshesExpanded, 2u);
    Result<RgbaImage> fromGpu = t.readback();
    ASSERT_TRUE(fromGpu.ok());
    ASSERT_TRUE(cpuRenderer.render(t, camera, itemsOf(doc, cpu)).ok());
    Result<RgbaImage> fromCpu = t.readback();
    ASSERT_TRUE(fromCpu.ok());
    expectSamePicture(*fromGpu, *fromCpu, "staged indices");
}

TEST_F(GpuVertexPassTest, RefusesRingsItCannotDraw) {
    SyntheticSceneInfo info;
    info.components = 1;
    const Document doc = syntheticScene(info);
    Evaluator gpu;
    gpu.setVertexPass(VertexPass::Gpu);
    gpu.evaluate(doc, 0.0f);
    RenderTarget t = target();
    Camera camera;
    std::vector<DrawItem> items = itemsOf(doc, gpu);
    ASSERT_EQ(items.size(), 1u);

    SceneRenderer cpuOnly = renderer(false);
    Result<RenderStats> noPass = cpuOnly.render(t, camera, items);
    ASSERT_FALSE(noPass.ok());
    EXPECT_NE(noPass.error().message.find("no GPU vertex pass"), std::string::npos) << noPass.error().message;

    SceneRenderer r = renderer(true);
    // Faces made for other counts than the rings'.
    RingSet fewer = *items[0].rings;
    fewer.rings.pop_back();
    DrawItem wrong = items[0];
    wrong.rings = &fewer;
    Result<RenderStats> mismatch = r.render(t, camera, std::vector<DrawItem>{wrong});
    ASSERT_FALSE(mismatch.ok());
    EXPECT_NE(mismatch.error().message.find("its faces are for"), std::string::npos)
        << mismatch.error().message;
    // A section index beyond the table: RingExpander::check, named for the component.
    RingSet broken = *items[0].rings;
    broken.rings[3].sectionB = 7;
    wrong.rings = &broken;
    Result<RenderStats> bad = r.render(t, camera, std::vector<DrawItem>{wrong});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("component"), std::string::npos) << bad.error().message;
    EXPECT_NE(bad.error().message.find("section 7"), std::string::npos) << bad.error().message;
    // The renderer is still usable after refusing.
    Result<RenderStats> fine = r.render(t, camera, items);
    ASSERT_TRUE(fine.ok()) << fine.error().message;
    EXPECT_EQ(fine->meshesExpanded, 1u);
}

TEST_F(GpuVertexPassTest, AutoTakesTheCpuPathOnLavapipeAndGpuIsHonoured) {
    ASSERT_EQ(context().device().kind, DeviceKind::Cpu) << "these tests run on lavapipe";
    Result<VertexPassDecision> automatic = chooseVertexPass(context(), VertexPassChoice::Auto);
    ASSERT_TRUE(automatic.ok()) << automatic.error().message;
    EXPECT_FALSE(automatic->gpu);
    EXPECT_NE(automatic->reason.find("CPU rasteriser"), std::string::npos) << automatic->reason;
    EXPECT_FALSE(automatic->fellBack) << "lavapipe on the CPU path is the plan, not a fallback";
    Result<VertexPassDecision> gpu = chooseVertexPass(context(), VertexPassChoice::Gpu);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    EXPECT_TRUE(gpu->gpu);
    Result<VertexPassDecision> cpu = chooseVertexPass(context(), VertexPassChoice::Cpu);
    ASSERT_TRUE(cpu.ok());
    EXPECT_FALSE(cpu->gpu);
    EXPECT_TRUE(RingExpander::supports(context()).ok());
    EXPECT_STREQ(toString(VertexPassChoice::Auto), "auto");
    EXPECT_STREQ(toString(VertexPassChoice::Gpu), "gpu");
}

// Faces that change while a component alternates between its buffer and its spare (the winding flips
// with the same counts): each buffer gets the indices it lacks, and the last picture is the CPU's.
TEST_F(GpuVertexPassTest, FacesThatChangeBetweenFramesInFlightReachEachBuffer) {
    LatheParams params;
    for (int i = 0; i <= 12; ++i) {
        const float x = static_cast<float>(i) * 0.25f;
        params.profile.points.push_back({x, 0.6f + 0.3f * std::sin(x * 2.0f)});
    }
    params.sampleLength = 0.1f;
    params.pointsPerRing = 24;
    params.capStart = params.capEnd = true;
    Result<RingSet> forward = latheRings(params);
    ASSERT_TRUE(forward.ok()) << forward.error().message;
    RingSet backward = *forward;
    backward.flipWinding = !forward->flipWinding;  // other faces (and normals), the same counts
    Mesh forwardFaces, backwardFaces, forwardMesh, backwardMesh;
    attachFaces(*forward, forwardFaces);
    attachFaces(backward, backwardFaces);
    expandRings(*forward, forwardMesh);
    expandRings(backward, backwardMesh);
    ASSERT_NE(forwardFaces.topology, backwardFaces.topology);

    SceneRenderer gpu = renderer(true);
    SceneRenderer cpu = renderer(false);
    RenderTarget t = target();
    Camera camera;
    camera.frameAll(ringBounds(*forward), 160.0f / 120.0f);
    std::uint64_t revision = 1;
    std::vector<std::uint64_t> indexBytes;
    for (int frame = 0; frame < 5; ++frame) {
        const bool back = frame % 2 == 1;
        DrawItem item;
        item.id = 1;
        item.mesh = back ? &backwardFaces : &forwardFaces;
        item.rings = back ? &backward : &*forward;
        item.meshRevision = revision++;
        item.culling = Culling::Back;
        Result<RenderStats> s = gpu.render(t, camera, std::vector<DrawItem>{item});
        ASSERT_TRUE(s.ok()) << s.error().message;
        indexBytes.push_back(s->meshBytesUploaded);
    }
    // Back faces culled, so indices of the wrong winding would leave the front of the picture empty.
    // Frames 0 and 1 fill the buffer and the spare; from then on each buffer already holds the faces of
    // the frame that lands in it (forward in one, backward in the other), so nothing is re-sent.
    EXPECT_GT(indexBytes[0], 0u);
    EXPECT_GT(indexBytes[1], 0u);
    EXPECT_EQ(indexBytes[2] + indexBytes[3] + indexBytes[4], 0u);

    // A second forward frame at once: its buffer is still drawing frame 4, so it swaps to the spare,
    // which holds frame 3's backward faces, and must re-send.
    DrawItem again;
    again.id = 1;
    again.mesh = &forwardFaces;
    again.rings = &*forward;
    again.meshRevision = revision++;
    again.culling = Culling::Back;
    Result<RenderStats> same = gpu.render(t, camera, std::vector<DrawItem>{again});
    ASSERT_TRUE(same.ok()) << same.error().message;
    EXPECT_GT(same->meshBytesUploaded, 0u) << "the spare held the backward faces";

    Result<RgbaImage> fromGpu = t.readback();
    ASSERT_TRUE(fromGpu.ok());
    DrawItem reference;
    reference.id = 1;
    reference.mesh = &forwardMesh;
    reference.meshRevision = 1;
    reference.culling = Culling::Back;
    ASSERT_TRUE(cpu.render(t, camera, std::vector<DrawItem>{reference}).ok());
    Result<RgbaImage> fromCpu = t.readback();
    ASSERT_TRUE(fromCpu.ok());
    expectSamePicture(*fromGpu, *fromCpu, "forward faces after five changes");
}

// The rule on other devices than lavapipe: a GPU takes the GPU path, and falls back to the CPU path,
// saying why, when it cannot run it; asking for the GPU path there is an error that says why.
TEST(VertexPassChoice, AGpuThatCannotRunThePassFallsBackSayingWhyAndGpuIsThenAnError) {
    const Result<void> ok;
    const Result<void> missing = fail("the GPU vertex pass needs the maintenance4 feature");
    Result<VertexPassDecision> discrete =
        decideVertexPass(VertexPassChoice::Auto, DeviceKind::Discrete, "RTX", ok);
    ASSERT_TRUE(discrete.ok());
    EXPECT_TRUE(discrete->gpu);
    EXPECT_NE(discrete->reason.find("\"RTX\" is a discrete GPU"), std::string::npos) << discrete->reason;
    Result<VertexPassDecision> integrated =
        decideVertexPass(VertexPassChoice::Auto, DeviceKind::Integrated, "iGPU", ok);
    ASSERT_TRUE(integrated.ok());
    EXPECT_TRUE(integrated->gpu);
    Result<VertexPassDecision> fallback =
        decideVertexPass(VertexPassChoice::Auto, DeviceKind::Discrete, "old", missing);
    ASSERT_TRUE(fallback.ok()) << "auto never fails";
    EXPECT_FALSE(fallback->gpu);
    EXPECT_TRUE(fallback->fellBack) << "the user is told";
    EXPECT_FALSE(discrete->fellBack);
    EXPECT_NE(fallback->reason.find("maintenance4"), std::string::npos) << fallback->reason;
    Result<VertexPassDecision> asked =
        decideVertexPass(VertexPassChoice::Gpu, DeviceKind::Discrete, "old", missing);
    ASSERT_FALSE(asked.ok());
    EXPECT_NE(asked.error().message.find("cannot run the GPU vertex pass: "), std::string::npos);
    EXPECT_NE(asked.error().message.find("maintenance4"), std::string::npos);
    Result<VertexPassDecision> cpu = decideVertexPass(VertexPassChoice::Cpu, DeviceKind::Discrete, "RTX", ok);
    ASSERT_TRUE(cpu.ok());
    EXPECT_FALSE(cpu->gpu);
    EXPECT_EQ(parseVertexPassChoice("gpu"), VertexPassChoice::Gpu);
    EXPECT_EQ(parseVertexPassChoice("auto"), VertexPassChoice::Auto);
    EXPECT_FALSE(parseVertexPassChoice("GPU").has_value());
    EXPECT_FALSE(parseVertexPassChoice("").has_value());
}

// A real device without what the pass needs (lavapipe with maintenance4 left off): refused by name,
// never a crash, and the CPU path still draws.
class DeviceWithoutMaintenance4 : public testing::RenderTest {
protected:
    void SetUp() override {
        ContextInfo info = testing::validatedInfo(log_, true);
        info.maintenance4 = false;
        Result<Context> c = Context::create(info);
        ASSERT_TRUE(c.ok()) << c.error().message;
        context_.emplace(std::move(*c));
    }
};

TEST_F(DeviceWithoutMaintenance4, IsRefusedForTheGpuPassAndDrawsOnTheCpuPath) {
    const Result<void> support = RingExpander::supports(context());
    ASSERT_FALSE(support.ok());
    EXPECT_NE(support.error().message.find("maintenance4"), std::string::npos) << support.error().message;
    Result<VertexPassDecision> asked = chooseVertexPass(context(), VertexPassChoice::Gpu);
    ASSERT_FALSE(asked.ok());
    EXPECT_NE(asked.error().message.find("maintenance4"), std::string::npos) << asked.error().message;
    SceneRendererInfo info;
    info.gpuVertexPass = true;
    Result<SceneRenderer> refused = SceneRenderer::create(context(), info);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("maintenance4"), std::string::npos) << refused.error().message;
    Result<RingExpander> expander = RingExpander::create(context());
    EXPECT_FALSE(expander.ok());

    Result<VertexPassDecision> automatic = chooseVertexPass(context(), VertexPassChoice::Auto);
    ASSERT_TRUE(automatic.ok());
    EXPECT_FALSE(automatic->gpu);
    Result<SceneRenderer> cpu = SceneRenderer::create(context());
    ASSERT_TRUE(cpu.ok()) << cpu.error().message;
    Result<RenderTarget> t = RenderTarget::create(context(), {64, 48, 1});
    ASSERT_TRUE(t.ok()) << t.error().message;
    SyntheticSceneInfo scene;
    scene.components = 2;
    const Document doc = syntheticScene(scene);
    Evaluator eval;
    eval.evaluate(doc, 1.0f);
    const std::vector<DrawItem> items = itemsOf(doc, eval);
    Result<RenderStats> drawn = cpu->render(*t, framing(items, 64.0f / 48.0f), items);
    ASSERT_TRUE(drawn.ok()) << drawn.error().message;
    EXPECT_EQ(drawn->meshesUploaded, 2u);
}

}  // namespace
}  // namespace sf
