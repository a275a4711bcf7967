#include "app/appearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <system_error>

namespace sf::editor {

std::span<const std::filesystem::path> defaultFontCandidates() {
    static const std::array<std::filesystem::path, 2> kCandidates = {
        "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",  // fonts-dejavu-core (Debian, Ubuntu)
        "/usr/share/fonts/dejavu/DejaVuSans.ttf",           // other distributions' layout
    };
    return kCandidates;
}

UiFont chooseUiFont(float uiScale, std::span<const std::filesystem::path> candidates) {
    const float scale = std::isfinite(uiScale) ? std::clamp(uiScale, 0.5f, 3.0f) : 1.0f;
    UiFont font;
    for (const std::filesystem::path& path : candidates) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(path, ec)) {
            font.path = path;
            // Whole pixels: a fractional size blurs every glyph's edges.
            font.pixels = std::round(kUiFontPixels * scale);
            font.globalScale = 1.0f;
            return font;
        }
    }
    font.globalScale = scale;
    font.note = "DejaVu Sans was not found (install fonts-dejavu-core); using the built-in font";
    return font;
}

bool parseTheme(std::string_view text, Theme& out) {
    if (text == "dark") {
        out = Theme::Dark;
    } else if (text == "light") {
        out = Theme::Light;
    } else {
        return false;
    }
    return true;
}

const char* toString(Theme theme) {
    return theme == Theme::Light ? "light" : "dark";
}

std::string fitText(std::string_view text, float room, const std::function<float(std::string_view)>& width) {
    if (width(text) <= room) return std::string(text);
    std::string shown(text);
    while (!shown.empty() && width(shown + "...") > room) {
        // One whole UTF-8 character off the end: its continuation bytes, then its first byte.
        while (!shown.empty() && (static_cast<unsigned char>(shown.back()) & 0xC0) == 0x80) shown.pop_back();
        if (!shown.empty()) shown.pop_back();
    }
    return shown + "...";
}

}  // namespace sf::editor
