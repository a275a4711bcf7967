// sketchform/core/utf8.hpp: well-formed UTF-8, for what a project or glTF file stores as text (component
// names, reference image paths, file names).
//
// Who may include: any module. Header only, no dependencies.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace sf {

// The length in bytes of the well-formed UTF-8 sequence (RFC 3629) that starts at s[at], or 0 when none
// does: a stray continuation byte, a truncated or overlong sequence, a surrogate (U+D800..U+DFFF), or
// anything past U+10FFFF. Precondition: at < s.size().
[[nodiscard]] inline std::size_t utf8SequenceAt(std::string_view s, std::size_t at) {
    const auto c = static_cast<unsigned char>(s[at]);
    const std::size_t length = c < 0x80           ? 1
                               : (c >> 5) == 0x6  ? 2
                               : (c >> 4) == 0xE  ? 3
                               : (c >> 3) == 0x1E ? 4
                                                  : 0;
    if (length == 0 || at + length > s.size()) return 0;
    std::uint32_t code = length == 1 ? c : c & (0x7Fu >> length);
    for (std::size_t k = 1; k < length; ++k) {
        const auto next = static_cast<unsigned char>(s[at + k]);
        if ((next & 0xC0) != 0x80) return 0;
        code = (code << 6) | (next & 0x3Fu);
    }
    constexpr std::uint32_t kLeast[] = {0, 0, 0x80, 0x800, 0x10000};  // shorter forms are overlong
    if (code < kLeast[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
    return length;
}

// Whether all of `s` is well-formed UTF-8 (what a JSON text can hold); the empty text is.
[[nodiscard]] inline bool isValidUtf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t length = utf8SequenceAt(s, i);
        if (length == 0) return false;
        i += length;
    }
    return true;
}

// `s` with each byte that does not start a well-formed sequence replaced by '?': text made valid for a
// JSON string, keeping every character that was.
[[nodiscard]] inline std::string sanitizedUtf8(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t length = utf8SequenceAt(s, i);
        if (length == 0) {
            out += '?';
            ++i;
        } else {
            out.append(s.substr(i, length));
            i += length;
        }
    }
    return out;
}

}  // namespace sf
