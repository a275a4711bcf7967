// app/appearance.hpp: the interface's font and colour theme (issue 17, "A readable interface"). Window-free:
// what to load and which colours, decided from the preferences; window/app.cpp applies it to Dear ImGui.
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace sf::editor {

// The UI font: DejaVu Sans (Debian's fonts-dejavu-core, which the install script installs), rasterised at
// the interface scale's own pixel size, so text is crisp at 1x and 2x instead of a scaled bitmap. The
// first of `candidates` that exists is taken; with none, ImGui's built-in bitmap font scaled by
// FontGlobalScale stands in (`path` empty, `note` says why).
inline constexpr float kUiFontPixels = 15.0f;  // at interface scale 1
struct UiFont {
    std::filesystem::path path;  // empty: the built-in font
    float pixels = kUiFontPixels;
    float globalScale = 1.0f;  // ImGuiIO::FontGlobalScale to apply
    std::string note;          // why the built-in font is used, or empty
};
[[nodiscard]] std::span<const std::filesystem::path> defaultFontCandidates();
[[nodiscard]] UiFont chooseUiFont(float uiScale, std::span<const std::filesystem::path> candidates);

// The colour theme: "dark" (the default) or "light". Both draw popups and modal dialogs on an opaque
// background, so what is behind a dialog never shows through its text.
enum class Theme { Dark, Light };
[[nodiscard]] bool parseTheme(std::string_view text, Theme& out);
[[nodiscard]] const char* toString(Theme theme);

// `text` cut to fit `room` (in whatever unit `width` measures: pixels of the interface font) with "..."
// at the end, whole UTF-8 characters only; as it is when it fits. Room for not even "..." gives "...".
// The status bar's message, which must stop short of the frame figures beside it.
[[nodiscard]] std::string fitText(std::string_view text, float room,
                                  const std::function<float(std::string_view)>& width);

}  // namespace sf::editor
