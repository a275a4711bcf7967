#include <sketchform/core/utf8.hpp>

#include <gtest/gtest.h>

#include <string>

namespace sf {
namespace {

TEST(Utf8, AcceptsWellFormedTextOfEveryLength) {
    EXPECT_TRUE(isValidUtf8(""));
    EXPECT_TRUE(isValidUtf8("vase"));
    EXPECT_TRUE(isValidUtf8("caf\xC3\xA9"));               // U+00E9, two bytes
    EXPECT_TRUE(isValidUtf8("\xE2\x82\xAC 5"));            // U+20AC, three
    EXPECT_TRUE(isValidUtf8("\xF0\x9F\xA6\x80 crab"));     // U+1F980, four
    EXPECT_TRUE(isValidUtf8("\xF4\x8F\xBF\xBF"));          // U+10FFFF, the last code point
    EXPECT_TRUE(isValidUtf8("\xED\x9F\xBF\xEE\x80\x80"));  // U+D7FF and U+E000, either side of the surrogates
    EXPECT_TRUE(isValidUtf8(std::string("a\0b", 3)));      // NUL is a character
}

TEST(Utf8, RefusesEveryKindOfMalformedSequence) {
    EXPECT_FALSE(isValidUtf8("\x80"));                  // a stray continuation byte
    EXPECT_FALSE(isValidUtf8("caf\xC3"));               // truncated at the end
    EXPECT_FALSE(isValidUtf8("\xE2\x82 x"));            // truncated before another character
    EXPECT_FALSE(isValidUtf8("\xC0\xAF"));              // '/' overlong in two bytes
    EXPECT_FALSE(isValidUtf8("\xE0\x80\xAF"));          // and in three
    EXPECT_FALSE(isValidUtf8("\xF0\x80\x80\xAF"));      // and in four
    EXPECT_FALSE(isValidUtf8("\xED\xA0\x80"));          // U+D800, a lone surrogate
    EXPECT_FALSE(isValidUtf8("\xED\xBF\xBF"));          // U+DFFF
    EXPECT_FALSE(isValidUtf8("\xF4\x90\x80\x80"));      // U+110000, past the last code point
    EXPECT_FALSE(isValidUtf8("\xF8\x88\x80\x80\x80"));  // five-byte forms are not UTF-8
    EXPECT_FALSE(isValidUtf8("\xFF"));
    EXPECT_FALSE(isValidUtf8("ok\xC3\x28"));  // a lead byte followed by a non-continuation
}

TEST(Utf8, SanitizingReplacesEachBadByteAndKeepsEveryGoodCharacter) {
    EXPECT_EQ(sanitizedUtf8(""), "");
    EXPECT_EQ(sanitizedUtf8("caf\xC3\xA9 \xF0\x9F\xA6\x80"), "caf\xC3\xA9 \xF0\x9F\xA6\x80");
    EXPECT_EQ(sanitizedUtf8("a\x80"
                            "b"),
              "a?b");
    EXPECT_EQ(sanitizedUtf8("\xC0\xAF"), "??");         // an overlong '/': both bytes
    EXPECT_EQ(sanitizedUtf8("\xED\xA0\x80z"), "???z");  // a surrogate
    EXPECT_EQ(sanitizedUtf8("end\xE2\x82"), "end??");   // truncated
    EXPECT_TRUE(isValidUtf8(sanitizedUtf8("\xFF\xFEx\xC3")));
    EXPECT_EQ(utf8SequenceAt("\xE2\x82\xAC", 0), 3u);
    EXPECT_EQ(utf8SequenceAt("\xE2\x82\xAC", 1), 0u);  // a continuation byte starts nothing
}

}  // namespace
}  // namespace sf
