#include <sketchform/render/sub_allocator.hpp>

#include <algorithm>
#include <cassert>
#include <iterator>
#include <utility>

namespace sf {
namespace {

[[maybe_unused]] bool isPowerOfTwo(std::uint64_t v) {
    return v != 0 && (v & (v - 1)) == 0;
}

}  // namespace

RangeAllocator::RangeAllocator(std::uint64_t capacity) : capacity_(capacity) {
    if (capacity_ > 0) free_.emplace(0, capacity_);
}

std::optional<std::uint64_t> RangeAllocator::allocate(std::uint64_t size, std::uint64_t alignment) {
    assert(isPowerOfTwo(alignment));
    if (size == 0 || size > capacity_) return std::nullopt;
    for (auto it = free_.begin(); it != free_.end(); ++it) {
        const std::uint64_t start = it->first;
        const std::uint64_t end = start + it->second;
        // Aligning up cannot overflow: start < capacity_, and an alignment beyond the capacity simply
        // makes only offset 0 eligible.
        const std::uint64_t aligned = (start + alignment - 1) & ~(alignment - 1);
        if (aligned < start || aligned > end || end - aligned < size) continue;
        // Split [start, end) into [start, aligned) free, [aligned, aligned + size) used, rest free.
        free_.erase(it);
        if (aligned > start) free_.emplace(start, aligned - start);
        if (aligned + size < end) free_.emplace(aligned + size, end - (aligned + size));
        used_ += size;
        return aligned;
    }
    return std::nullopt;
}

void RangeAllocator::free(std::uint64_t offset, std::uint64_t size) {
    assert(size > 0 && offset + size <= capacity_ && size <= used_);
    auto next = free_.lower_bound(offset);
    // A double free or a wrong size would overlap a free neighbour.
    assert(next == free_.end() || next->first >= offset + size);
    std::uint64_t start = offset;
    std::uint64_t end = offset + size;
    if (next != free_.begin()) {
        auto prev = std::prev(next);
        assert(prev->first + prev->second <= offset);
        if (prev->first + prev->second == offset) {
            start = prev->first;
            free_.erase(prev);
        }
    }
    if (next != free_.end() && next->first == end) {
        end += next->second;
        free_.erase(next);
    }
    free_.emplace(start, end - start);
    used_ -= size;
}

std::uint64_t RangeAllocator::largestFreeRange() const {
    std::uint64_t largest = 0;
    for (const auto& [offset, size] : free_) largest = std::max(largest, size);
    return largest;
}

SubAllocator::SubAllocator(AddBlock addBlock, std::uint64_t blockSize)
    : addBlock_(std::move(addBlock)), blockSize_(blockSize) {
    assert(blockSize_ > 0);
}

SubAllocation SubAllocator::allocate(std::uint64_t size, std::uint64_t alignment) {
    if (size == 0) return {};
    for (std::size_t i = 0; i < blocks_.size(); ++i) {
        if (std::optional<std::uint64_t> offset = blocks_[i].allocate(size, alignment)) {
            return {static_cast<std::uint32_t>(i), *offset, size};
        }
    }
    const std::uint64_t capacity = std::max(size, blockSize_);
    const auto index = static_cast<std::uint32_t>(blocks_.size());
    if (index == SubAllocation::kInvalidBlock || !addBlock_(index, capacity)) return {};
    blocks_.emplace_back(capacity);
    // A new block's offset 0 satisfies every alignment.
    const std::optional<std::uint64_t> offset = blocks_.back().allocate(size, alignment);
    assert(offset && *offset == 0);
    return {index, offset.value_or(0), size};
}

void SubAllocator::free(const SubAllocation& allocation) {
    if (!allocation.valid()) return;
    assert(allocation.block < blocks_.size());
    blocks_[allocation.block].free(allocation.offset, allocation.size);
}

std::uint64_t SubAllocator::usedBytes() const {
    std::uint64_t used = 0;
    for (const RangeAllocator& b : blocks_) used += b.usedBytes();
    return used;
}

}  // namespace sf
