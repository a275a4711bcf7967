#include "view/scene_view.hpp"

#include <sketchform/render/frustum.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>

namespace sf {

std::vector<DrawItem> drawItems(const Document& doc, const Evaluator& eval) {
    std::vector<DrawItem> items;
    items.reserve(doc.size());
    const bool gpu = eval.vertexPass() == VertexPass::Gpu;
    for (const Component& c : doc.components()) {
        // The GPU path draws the faces with the rings' vertices: nothing here expands on the CPU. A
        // subdivided component has no rings in either path: its mesh is whole (eval/evaluator.hpp).
        const Mesh* mesh = gpu ? eval.faces(c.id) : eval.mesh(c.id);
        const RingSet* rings = gpu ? eval.rings(c.id) : nullptr;
        const Placement* placement = eval.placement(c.id);
        if (!mesh || (!rings && mesh->empty()) || !placement || !placement->visible) continue;
        DrawItem item;
        item.id = c.id;
        item.mesh = mesh;
        item.rings = rings;
        item.meshRevision = eval.meshRevision(c.id);
        item.world = placement->world;
        item.colour = placement->colour;
        items.push_back(item);
    }
    return items;
}

Bounds worldBounds(const std::vector<DrawItem>& items) {
    Bounds total;
    for (const DrawItem& item : items) {
        const Bounds local = item.rings ? ringBounds(*item.rings) : computeBounds(*item.mesh);
        if (local.empty) continue;
        const Bounds world = transformBounds(local, item.world);
        total.lo = total.empty ? world.lo : glm::min(total.lo, world.lo);
        total.hi = total.empty ? world.hi : glm::max(total.hi, world.hi);
        total.empty = false;
    }
    return total;
}

std::span<const DetailLevel> PreviewDetail::choose(const Document& doc, const Evaluator& eval,
                                                   const Camera& camera, glm::vec2 viewport,
                                                   const DetailFrame& frame) {
    levels_.assign(doc.size(), DetailLevel{});
    if (frame.viewStill || frame.finalQuality || viewport.x <= 0.0f || viewport.y <= 0.0f) return levels_;
    DetailFrame moving = frame;
    moving.pressure = pressure_;
    const Frustum frustum = Frustum::fromViewProjection(camera.viewProjection(viewport.x / viewport.y));
    for (std::size_t k = 0; k < doc.size(); ++k) {
        const ComponentId id = doc.components()[k].id;
        const Placement* placed = eval.placement(id);
        // Never generated: full detail, to have something to show.
        if (!eval.faces(id) || !placed) continue;
        const Bounds world = transformBounds(eval.localBounds(id), placed->world);
        if (!frustum.intersects(world)) {
            levels_[k] = kDeferDetail;
            continue;
        }
        const auto previous = sizeLevels_.find(id);
        const DetailChoice choice = chooseDetail(
            world, camera, viewport, moving, previous == sizeLevels_.end() ? kNoSizeLevel : previous->second);
        sizeLevels_[id] = choice.sizeLevel;
        levels_[k] = previewDetail(choice.level);
    }
    return levels_;
}

float largestScale(const glm::mat4& world) {
    return std::max({glm::length(glm::vec3(world[0])), glm::length(glm::vec3(world[1])),
                     glm::length(glm::vec3(world[2]))});
}

bool ScreenDetail::same(const ViewKey& a, const ViewKey& b) {
    return a.camera == b.camera && a.viewport == b.viewport && a.document == b.document &&
           a.pressure == b.pressure && a.still == b.still && a.settings == b.settings;
}

std::span<const DetailLevel> ScreenDetail::choose(const Document& doc, const Evaluator& eval,
                                                  const Camera& camera, glm::vec2 viewport,
                                                  const DetailFrame& frame) {
    levels_.assign(doc.size(), DetailLevel{});
    measured_ = 0;
    if (frame.finalQuality || viewport.x <= 0.0f || viewport.y <= 0.0f) return levels_;
    // Components that left the document are forgotten now and then (their hysteresis with them).
    ++frame_;
    if (seen_.size() > 2 * doc.size() + 64) {
        std::erase_if(seen_, [&](const auto& item) { return item.second.frame + 1 < frame_; });
    }
    const bool pressed = frame.pressure.level > 0 && !frame.viewStill;
    const ViewKey view{camera,          viewport,      doc.revision(), frame.pressure.level,
                       frame.viewStill, settingsStamp_};
    const bool sameView = lastView_ && same(*lastView_, view);
    lastView_ = view;
    const Frustum frustum = Frustum::fromViewProjection(camera.viewProjection(viewport.x / viewport.y));
    for (std::size_t k = 0; k < doc.size(); ++k) {
        const Component& c = doc.components()[k];
        Seen& seen = seen_[c.id];
        seen.frame = frame_;
        const std::uint64_t revision = eval.meshRevision(c.id);
        if (sameView && revision != 0 && seen.chosenRevision == revision) {
            const Placement* placed = eval.placement(c.id);
            if (placed && placed->world == seen.chosenWorld && !eval.error(c.id)) {
                levels_[k] = seen.chosen;
                continue;
            }
        }
        seen.chosenRevision = 0;
        ++measured_;
        const Seen before = seen;
        // Keeps this choice for the next frames if it left the hysteresis as it found it.
        auto keep = [&](const DetailLevel& level, const glm::mat4& world) {
            if (revision == 0 || seen.screen != before.screen || seen.sizeLevel != before.sizeLevel) return;
            seen.chosenRevision = revision;
            seen.chosenWorld = world;
            seen.chosen = level;
        };
        // A coarse level that failed to generate (a sweep whose rays miss at few rings, say) is not asked
        // for again: the ceiling comes down below it, and this frame is full detail.
        if (eval.error(c.id) && !seen.screen.full()) {
            if (seen.screen.along > 0) seen.ceiling.along = static_cast<std::uint8_t>(seen.screen.along - 1);
            if (seen.screen.around > 0)
                seen.ceiling.around = static_cast<std::uint8_t>(seen.screen.around - 1);
            seen.screen = DetailLevel{};
        }
        const Placement* placed = eval.placement(c.id);
        const DetailErrors* errors = eval.detailErrors(c.id);
        // Never generated (or failed): full detail, to have something to show and to measure.
        if (!eval.faces(c.id) || !placed || !errors) continue;
        const Bounds world = transformBounds(eval.localBounds(c.id), placed->world);
        if (!frustum.intersects(world)) {
            levels_[k] = kDeferDetail;
            keep(kDeferDetail, placed->world);
            continue;
        }
        // Detail lowers subdivision before the curves (eval/evaluator.hpp), and the tables measure the
        // curves alone: a subdivided component stays at full detail.
        const Component* shaped = c.mirrorOf != kNoComponent ? doc.find(c.mirrorOf) : &c;
        if (shaped && shaped->subdivision > 0) {
            seen.screen = DetailLevel{};
        } else {
            seen.screen = chooseScreenDetail(
                *errors, pixelsPerUnit(world, largestScale(placed->world), camera, viewport), seen.screen,
                settings_, seen.ceiling);
        }
        DetailLevel level = seen.screen;
        const DetailChoice preview = chooseDetail(world, camera, viewport, frame, seen.sizeLevel, preview_);
        seen.sizeLevel = preview.sizeLevel;
        if (pressed && preview.level > std::max(level.along, level.around)) {
            // The preview's extra levels keep its floor of points per ring.
            level.along = std::max(level.along, preview.level);
            level.around = std::max(level.around, preview.level);
            level.minPointsPerRing = static_cast<std::uint8_t>(kMinPreviewPointsPerRing);
        }
        levels_[k] = level;
        keep(level, placed->world);
    }
    return levels_;
}

}  // namespace sf
