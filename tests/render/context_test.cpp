#include <sketchform/render/context.hpp>

#include "render/render_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace sf {
namespace {

using ContextTest = testing::RenderTest;

// Sets an environment variable for one scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value) {
            setenv(name, value, 1);
        } else {
            unsetenv(name);
        }
    }
    ~ScopedEnv() {
        if (old_) {
            setenv(name_, old_->c_str(), 1);
        } else {
            unsetenv(name_);
        }
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST_F(ContextTest, CreatesOnLavapipeWithValidationOn) {
    EXPECT_TRUE(context().validationEnabled());
    EXPECT_EQ(context().device().kind, DeviceKind::Cpu) << context().device().name;
    EXPECT_NE(context().device().name.find("llvmpipe"), std::string::npos);
    EXPECT_GE(context().device().apiVersion, (1u << 22) | (3u << 12));  // 1.3
    EXPECT_TRUE(context().validation().clean());
}

TEST_F(ContextTest, SynchronisationValidationIsOffUnlessAsked) {
    EXPECT_FALSE(context().synchronizationValidationEnabled());
}

using SyncValidatedContextTest = testing::SyncValidatedRenderTest;

TEST_F(SyncValidatedContextTest, TurnsOnSynchronisationValidation) {
    EXPECT_TRUE(context().validationEnabled());
    EXPECT_TRUE(context().synchronizationValidationEnabled());
    EXPECT_TRUE(context().validation().clean());
}

TEST(Context, SynchronisationValidationNeedsValidation) {
    ContextInfo info;
    info.synchronizationValidation = true;
    Result<Context> c = Context::create(info);
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_FALSE(c->validationEnabled());
    EXPECT_FALSE(c->synchronizationValidationEnabled());
}

TEST(Context, ListsLavapipeAsUsable) {
    Result<std::vector<DeviceInfo>> devices = listDevices();
    ASSERT_TRUE(devices.ok()) << devices.error().message;
    bool found = false;
    for (const DeviceInfo& d : *devices) {
        if (d.name.find("llvmpipe") != std::string::npos) {
            found = true;
            EXPECT_TRUE(d.usable) << d.unusableReason;
            EXPECT_EQ(d.apiVersionText.substr(0, 3), "1.3");
            EXPECT_GE(d.maxImageDimension2D, 4096u);
        }
    }
    EXPECT_TRUE(found);
}

TEST(Context, ForcesADeviceByCaseInsensitiveName) {
    ContextInfo info;
    info.deviceName = "LLVMPIPE";
    Result<Context> c = Context::create(info);
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_NE(c->device().name.find("llvmpipe"), std::string::npos);
}

TEST(Context, AnUnknownDeviceNameIsAnErrorListingTheDevices) {
    ContextInfo info;
    info.deviceName = "no such gpu";
    Result<Context> c = Context::create(info);
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.error().message.find("no such gpu"), std::string::npos) << c.error().message;
    EXPECT_NE(c.error().message.find("llvmpipe"), std::string::npos) << c.error().message;
}

TEST(Context, TheEnvironmentVariableForcesADeviceAndTheFieldWins) {
    ScopedEnv env("SKETCHFORM_DEVICE", "nothing-like-this");
    Result<Context> c = Context::create();
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.error().message.find("SKETCHFORM_DEVICE"), std::string::npos) << c.error().message;
    ContextInfo info;
    info.deviceName = "llvmpipe";
    EXPECT_TRUE(Context::create(info).ok());
}

TEST(Context, NoDriverIsAClearErrorNotACrash) {
    ScopedEnv icd("VK_ICD_FILENAMES", "/nonexistent/no_icd.json");
    ScopedEnv driverFiles("VK_DRIVER_FILES", "/nonexistent/no_icd.json");
    for (bool validation : {false, true}) {
        ContextInfo info;
        info.validation = validation;
        Result<Context> c = Context::create(info);
        ASSERT_FALSE(c.ok());
        EXPECT_NE(c.error().message.find("no Vulkan driver"), std::string::npos) << c.error().message;
    }
    Result<std::vector<DeviceInfo>> devices = listDevices();
    ASSERT_FALSE(devices.ok());
    EXPECT_NE(devices.error().message.find("no Vulkan driver"), std::string::npos);
}

}  // namespace
}  // namespace sf
