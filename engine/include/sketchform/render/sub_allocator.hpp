// sketchform/render/sub_allocator.hpp: offset allocation inside large memory blocks, the bookkeeping half
// of the renderer's GPU memory (DESIGN.md: no Vulkan Memory Allocator in Debian, so buffer memory comes
// from a small, tested sub-allocator of large blocks rather than one vkAllocateMemory per mesh).
//
// Who may include: render and its tests. Vulkan-free: it hands out offsets, and the renderer binds the
// VkDeviceMemory it allocated for each block (engine/src/render/gpu_memory.cpp).
//
// RangeAllocator manages one block [0, capacity): first fit over a free list sorted by offset. An
// allocation starts at the lowest offset that is a multiple of its alignment and lies in a free range
// long enough for it, so the result is deterministic (the unit tests compare it with a brute-force
// search). The padding skipped for alignment stays free. Freeing merges the range with free neighbours,
// so a block whose allocations are all freed is one free range again. Cost: allocate O(free ranges),
// free O(log free ranges).
//
// SubAllocator is a list of blocks of `blockSize` bytes (a request larger than blockSize gets a block of
// exactly its size). It tries the blocks in creation order and, when none fits, asks its AddBlock
// callback to back a new one; if the callback refuses (the device is out of memory), allocate returns an
// invalid SubAllocation. Blocks are never given back while the SubAllocator lives (an emptied block is
// reused by the next allocations).
//
// Sizes and offsets are bytes. Alignments must be powers of two (asserted; Vulkan guarantees it for
// VkMemoryRequirements). A size of 0 never allocates. Freeing something twice or that was not allocated
// is a programmer error (asserted in debug builds).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace sf {

class RangeAllocator {
public:
    explicit RangeAllocator(std::uint64_t capacity);

    // The offset of a new range of `size` bytes aligned to `alignment`, or nullopt when no free range
    // fits (or size is 0).
    [[nodiscard]] std::optional<std::uint64_t> allocate(std::uint64_t size, std::uint64_t alignment);
    // Frees a range returned by allocate, with the size it was allocated with.
    void free(std::uint64_t offset, std::uint64_t size);

    [[nodiscard]] std::uint64_t capacity() const { return capacity_; }
    [[nodiscard]] std::uint64_t usedBytes() const { return used_; }
    [[nodiscard]] bool empty() const { return used_ == 0; }
    [[nodiscard]] std::size_t freeRangeCount() const { return free_.size(); }
    [[nodiscard]] std::uint64_t largestFreeRange() const;

private:
    std::uint64_t capacity_;
    std::uint64_t used_ = 0;
    std::map<std::uint64_t, std::uint64_t> free_;  // offset -> size; disjoint, never adjacent
};

struct SubAllocation {
    static constexpr std::uint32_t kInvalidBlock = ~std::uint32_t{0};
    std::uint32_t block = kInvalidBlock;  // index in creation order
    std::uint64_t offset = 0;             // bytes from the block's start
    std::uint64_t size = 0;               // as requested
    [[nodiscard]] bool valid() const { return block != kInvalidBlock; }
};

class SubAllocator {
public:
    // Called with the new block's index (== blockCount() before the call) and its size in bytes; returns
    // false when the block cannot be backed.
    using AddBlock = std::function<bool(std::uint32_t block, std::uint64_t size)>;

    static constexpr std::uint64_t kDefaultBlockSize = std::uint64_t{64} << 20;  // 64 MiB

    // Precondition: blockSize > 0.
    explicit SubAllocator(AddBlock addBlock, std::uint64_t blockSize = kDefaultBlockSize);

    // First fit over the blocks in order, then a new block. Invalid when size is 0 or AddBlock refused.
    [[nodiscard]] SubAllocation allocate(std::uint64_t size, std::uint64_t alignment);
    // Precondition: `allocation` came from this allocator and is not yet freed. Invalid ones are ignored.
    void free(const SubAllocation& allocation);

    [[nodiscard]] std::size_t blockCount() const { return blocks_.size(); }
    [[nodiscard]] const RangeAllocator& block(std::size_t index) const { return blocks_[index]; }
    [[nodiscard]] std::uint64_t blockSize() const { return blockSize_; }
    [[nodiscard]] std::uint64_t usedBytes() const;

private:
    AddBlock addBlock_;
    std::uint64_t blockSize_;
    std::vector<RangeAllocator> blocks_;
};

}  // namespace sf
