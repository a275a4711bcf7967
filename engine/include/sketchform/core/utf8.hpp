// sketchform/core/utf8.hpp: whether text is well-formed UTF-8, for what a project file stores (component
// names, reference image paths).
//
// Who may include: any module. Header only, no dependencies.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sf {

// Well-formed UTF-8 (RFC 3629): no stray continuation bytes, no truncated or overlong sequences, no
// surrogates (U+D800..U+DFFF), nothing past U+10FFFF. What a JSON text can hold; the empty text is.
[[nodiscard]] inline bool isValidUtf8(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const auto c = static_cast<unsigned char>(s[i]);
        const std::size_t length = c < 0x80           ? 1
                                   : (c >> 5) == 0x6  ? 2
                                   : (c >> 4) == 0xE  ? 3
                                   : (c >> 3) == 0x1E ? 4
                                                      : 0;
        if (length == 0 || i + length > s.size()) return false;
        std::uint32_t code = length == 1 ? c : c & (0x7Fu >> length);
        for (std::size_t k = 1; k < length; ++k) {
            const auto next = static_cast<unsigned char>(s[i + k]);
            if ((next & 0xC0) != 0x80) return false;
            code = (code << 6) | (next & 0x3Fu);
        }
        constexpr std::uint32_t kLeast[] = {0, 0, 0x80, 0x800, 0x10000};  // shorter forms are overlong
        if (code < kLeast[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        i += length;
    }
    return true;
}

}  // namespace sf
