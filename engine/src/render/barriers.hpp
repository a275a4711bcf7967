// engine/src/render/barriers.hpp: the pipeline barriers the renderer records, built from named uses of a
// resource. Private to engine/src/render. Header-only: every function is a few assignments.
//
// A barrier orders what came before (its source use) against what follows (its destination use), and for
// an image moves it between layouts. Every barrier covers the whole resource: images here have one mip
// level and one layer, buffers are barriered whole.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>

namespace sf::render {

// What a command does to a resource: the stages it runs in and the accesses it makes there.
struct Use {
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;

    // The same stages with no access, as a source after reads: they leave nothing to make available, so
    // only the execution order matters.
    [[nodiscard]] constexpr Use stagesOnly() const { return {stages, VK_ACCESS_2_NONE}; }
};

// The uses the renderer's barriers are made of.
namespace use {
inline constexpr Use kCopyRead{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
inline constexpr Use kCopyWrite{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT};
inline constexpr Use kBlitRead{VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
// A window underlay read into its window: blitted (scaled or converted) or copied (render/ui_pass.cpp).
inline constexpr Use kUnderlayRead{VK_PIPELINE_STAGE_2_BLIT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                                   VK_ACCESS_2_TRANSFER_READ_BIT};
// Any transfer command (clear, blit, copy) writing.
inline constexpr Use kTransferWrite{VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT};
inline constexpr Use kHostRead{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
inline constexpr Use kSampled{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
inline constexpr Use kColourWrite{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
inline constexpr Use kColourAttachment{
    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
inline constexpr Use kDepthAttachment{
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
// A RenderTarget's colour image between frames: drawn as an attachment, perhaps sampled since.
inline constexpr Use kRenderedColour{
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
// Vertex and index buffers read by draws.
inline constexpr Use kVertexInput{
    VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT,
    VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT};
// Storage buffers a compute shader writes (the GPU vertex pass, render/ring_expander.hpp) and reads.
// Its vertex streams are then read as vertex input (kComputeWrite -> kVertexInput) or copied out
// (kComputeWrite -> kCopyRead); before the next dispatch rewrites them, those reads must be done
// (kVertexInput.stagesOnly() | kCopyRead.stagesOnly() -> kComputeWrite, see combined()).
inline constexpr Use kComputeWrite{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
inline constexpr Use kComputeRead{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT};
}  // namespace use

// Both uses at once: their stages and their accesses.
[[nodiscard]] constexpr Use combined(Use a, Use b) {
    return {a.stages | b.stages, a.access | b.access};
}

// Any of the three barrier structs, `sType` and masks set, the rest zero.
template <class Barrier>
[[nodiscard]] constexpr Barrier barrierOf(VkStructureType type, Use before, Use after) {
    Barrier b{};
    b.sType = type;
    b.srcStageMask = before.stages;
    b.srcAccessMask = before.access;
    b.dstStageMask = after.stages;
    b.dstAccessMask = after.access;
    return b;
}

// Mip 0, layer 0 of a one-level, one-layer image.
[[nodiscard]] constexpr VkImageSubresourceRange wholeImage(
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT) {
    return {aspect, 0, 1, 0, 1};
}

// `image` moved from layout `from` (UNDEFINED: its contents discarded) to `to` (the same layout: no
// transition, only the ordering), after `before` and ahead of `after`.
[[nodiscard]] inline VkImageMemoryBarrier2 imageBarrier(
    VkImage image, VkImageLayout from, VkImageLayout to, Use before, Use after,
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT) {
    auto b = barrierOf<VkImageMemoryBarrier2>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2, before, after);
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = wholeImage(aspect);
    return b;
}

// The whole of `buffer`, after `before` and ahead of `after`.
[[nodiscard]] inline VkBufferMemoryBarrier2 bufferBarrier(VkBuffer buffer, Use before, Use after) {
    auto b = barrierOf<VkBufferMemoryBarrier2>(VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2, before, after);
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = buffer;
    b.size = VK_WHOLE_SIZE;
    return b;
}

// Records one vkCmdPipelineBarrier2 holding `images` and `buffers`.
inline void recordBarriers(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
                           std::span<const VkBufferMemoryBarrier2> buffers = {}) {
    VkDependencyInfo dependency{};
    dependency.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dependency.imageMemoryBarrierCount = static_cast<std::uint32_t>(images.size());
    dependency.pImageMemoryBarriers = images.empty() ? nullptr : images.data();
    dependency.bufferMemoryBarrierCount = static_cast<std::uint32_t>(buffers.size());
    dependency.pBufferMemoryBarriers = buffers.empty() ? nullptr : buffers.data();
    vkCmdPipelineBarrier2(cmd, &dependency);
}

inline void recordBarrier(VkCommandBuffer cmd, const VkImageMemoryBarrier2& image) {
    recordBarriers(cmd, {&image, 1});
}
inline void recordBarrier(VkCommandBuffer cmd, const VkBufferMemoryBarrier2& buffer) {
    recordBarriers(cmd, {}, {&buffer, 1});
}

// Records a global memory barrier: every resource, after `before` and ahead of `after`.
inline void recordMemoryBarrier(VkCommandBuffer cmd, Use before, Use after) {
    const auto b = barrierOf<VkMemoryBarrier2>(VK_STRUCTURE_TYPE_MEMORY_BARRIER_2, before, after);
    VkDependencyInfo dependency{};
    dependency.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

}  // namespace sf::render
