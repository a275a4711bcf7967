// sketchform/render/deferred.hpp: deferred destruction by frame serial (STYLE.md, "GPU lifetimes").
//
// Who may include: render and its tests. Vulkan-free: it holds callbacks, so its ordering rules are unit
// tested without a device.
//
// Contract: frames get increasing serials (1, 2, ...). A resource that frame S may still use is queued
// with serial S when its owner drops it; collect(completed) runs, in queueing order, every callback whose
// serial is <= completed, where `completed` is a serial up to which every frame is known to have finished
// on the GPU (its fence waited, and every earlier frame's too). flushAll() runs everything; call it only
// after vkDeviceWaitIdle. Not thread-safe: the renderer queues and collects on one thread.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <utility>

namespace sf {

class DeferredDeleter {
public:
    DeferredDeleter() = default;
    DeferredDeleter(const DeferredDeleter&) = delete;
    DeferredDeleter& operator=(const DeferredDeleter&) = delete;
    // Unflushed callbacks are a programmer error (a leak of GPU objects): asserted.
    ~DeferredDeleter();

    void defer(std::uint64_t serial, std::function<void()> destroy);
    // Returns how many callbacks ran.
    std::size_t collect(std::uint64_t completedSerial);
    std::size_t flushAll();
    [[nodiscard]] std::size_t pending() const { return queue_.size(); }

private:
    // Serials are queued in non-decreasing order (asserted), so collecting pops from the front.
    std::deque<std::pair<std::uint64_t, std::function<void()>>> queue_;
};

}  // namespace sf
