#include <sketchform/render/deferred.hpp>

#include <cassert>

namespace sf {

DeferredDeleter::~DeferredDeleter() {
    assert(queue_.empty());
}

void DeferredDeleter::defer(std::uint64_t serial, std::function<void()> destroy) {
    assert(queue_.empty() || queue_.back().first <= serial);
    queue_.emplace_back(serial, std::move(destroy));
}

std::size_t DeferredDeleter::collect(std::uint64_t completedSerial) {
    std::size_t ran = 0;
    while (!queue_.empty() && queue_.front().first <= completedSerial) {
        // Pop before running: a callback may drop another resource, which queues behind it.
        std::function<void()> destroy = std::move(queue_.front().second);
        queue_.pop_front();
        destroy();
        ++ran;
    }
    return ran;
}

std::size_t DeferredDeleter::flushAll() {
    std::size_t ran = 0;
    while (!queue_.empty()) {
        std::function<void()> destroy = std::move(queue_.front().second);
        queue_.pop_front();
        destroy();
        ++ran;
    }
    return ran;
}

}  // namespace sf
