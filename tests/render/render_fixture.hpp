// A Context on lavapipe with validation on, for every render test. Any validation warning or error,
// including those reported while the Context is destroyed, fails the test. SyncValidatedRenderTest
// also turns on the layer's synchronisation validation (hazards between commands).
#pragma once

#include <sketchform/render/context.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace sf::testing {

struct ValidationLog {
    std::mutex mutex;
    std::vector<std::string> messages;
};

inline ContextInfo validatedInfo(const std::shared_ptr<ValidationLog>& log, bool synchronization = false) {
    ContextInfo info;
    info.validation = true;
    info.synchronizationValidation = synchronization;
    info.onValidationMessage = [log](bool error, std::string_view message) {
        std::lock_guard lock(log->mutex);
        log->messages.push_back(std::string(error ? "error: " : "warning: ") + std::string(message));
    };
    return info;
}

class RenderTest : public ::testing::Test {
protected:
    void SetUp() override {
        Result<Context> c = Context::create(validatedInfo(log_, synchronizationValidation_));
        ASSERT_TRUE(c.ok()) << c.error().message;
        context_.emplace(std::move(*c));
    }
    // Tests create their targets and renderers as locals, gone before this runs.
    void TearDown() override {
        context_.reset();
        std::lock_guard lock(log_->mutex);
        std::string all;
        for (const std::string& m : log_->messages) all += m + "\n";
        EXPECT_TRUE(log_->messages.empty()) << all;
    }
    Context& context() { return *context_; }

    std::shared_ptr<ValidationLog> log_ = std::make_shared<ValidationLog>();
    std::optional<Context> context_;
    bool synchronizationValidation_ = false;
};

class SyncValidatedRenderTest : public RenderTest {
protected:
    SyncValidatedRenderTest() { synchronizationValidation_ = true; }
};

}  // namespace sf::testing
