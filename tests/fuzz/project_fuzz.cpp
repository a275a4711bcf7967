// libFuzzer entry point for the project loader: any bytes must give a Document or an error, never a
// crash, a sanitizer report, a hang or an exception.
#include <sketchform/io/project.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto result = sf::parseProject(text, "fuzz");
    // A document that loads must also save and load again to the same components and timeline: the
    // fuzzer then explores the writer and the round trip too.
    if (result.ok()) {
        const std::string saved = sf::serializeProject(*result);
        auto again = sf::parseProject(saved, "fuzz round trip");
        if (!again.ok() || again->size() != result->size()) __builtin_trap();
        if (!(again->timeline() == result->timeline())) __builtin_trap();
        for (std::size_t i = 0; i < result->size(); ++i) {
            sf::Component a = result->components()[i];
            sf::Component b = again->components()[i];
            a.revision = b.revision = 0;
            if (!(a == b)) __builtin_trap();
        }
    } else if (result.error().message.empty()) {
        __builtin_trap();
    }
    return 0;
}
