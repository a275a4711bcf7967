#include "app/paths.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace sf::editor {
namespace {

EnvLookup fakeEnv(std::map<std::string, std::string> vars) {
    return [vars = std::move(vars)](const char* name) -> const char* {
        const auto it = vars.find(name);
        return it == vars.end() ? nullptr : it->second.c_str();
    };
}

TEST(Paths, UseTheXdgDirectoriesWhenSet) {
    const EnvLookup env =
        fakeEnv({{"XDG_CONFIG_HOME", "/cfg"}, {"XDG_STATE_HOME", "/state"}, {"HOME", "/home/a"}});
    EXPECT_EQ(*configDirectory(env), "/cfg/sketchform");
    EXPECT_EQ(*recoveryDirectory(env), "/state/sketchform/recovery");
    EXPECT_EQ(keymapFile(*configDirectory(env)), "/cfg/sketchform/keymap.txt");
}

TEST(Paths, FallBackToHomeWhenXdgIsUnsetEmptyOrRelative) {
    for (const char* xdg : {"", "relative/dir"}) {
        const EnvLookup env =
            fakeEnv({{"XDG_CONFIG_HOME", xdg}, {"XDG_STATE_HOME", xdg}, {"HOME", "/home/a"}});
        EXPECT_EQ(*configDirectory(env), "/home/a/.config/sketchform") << "'" << xdg << "'";
        EXPECT_EQ(*recoveryDirectory(env), "/home/a/.local/state/sketchform/recovery");
    }
    EXPECT_EQ(*configDirectory(fakeEnv({{"HOME", "/h"}})), "/h/.config/sketchform");
}

TEST(Paths, FailWithAReasonWhenThereIsNoHome) {
    Result<std::filesystem::path> none = configDirectory(fakeEnv({}));
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("HOME"), std::string::npos);
    EXPECT_FALSE(recoveryDirectory(fakeEnv({{"HOME", "home"}})).ok()) << "a relative HOME is no home";
}

TEST(Paths, TheProcessEnvironmentIsRead) {
    EXPECT_EQ(processEnvironment()("SKETCHFORM_SURELY_UNSET_VARIABLE"), nullptr);
    ::setenv("SKETCHFORM_PATHS_TEST", "/x", 1);
    EXPECT_STREQ(processEnvironment()("SKETCHFORM_PATHS_TEST"), "/x");
    ::unsetenv("SKETCHFORM_PATHS_TEST");
}

}  // namespace
}  // namespace sf::editor
