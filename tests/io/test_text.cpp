// io/text: messages made fit for one line of a terminal, and JSON syntax errors in plain words.
#include <gtest/gtest.h>

#include <string>

#include "texstitch/io/text.h"

namespace texstitch {
namespace {

TEST(text, printable_keeps_utf8_and_escapes_control_and_invalid_bytes) {
    // Well-formed UTF-8 of 1 to 4 bytes is kept: e-acute, the euro sign, U+1F600.
    const std::string ok = "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 a\\b";
    EXPECT_EQ(io::printable(ok), ok);
    EXPECT_EQ(io::printable("a\nb\tc\rd\x1B[31m\x7F"), "a\\x0Ab\\x09c\\x0Dd\\x1B[31m\\x7F");
    EXPECT_EQ(io::printable(std::string("nul\0x", 5)), "nul\\x00x");
    EXPECT_EQ(io::printable("\"com\xBF\""), "\"com\\xBF\"");        // a stray continuation byte
    EXPECT_EQ(io::printable("\xC0\xAF"), "\\xC0\\xAF");              // overlong '/'
    EXPECT_EQ(io::printable("\xE0\x80\xAF"), "\\xE0\\x80\\xAF");      // overlong, 3 bytes
    EXPECT_EQ(io::printable("\xED\xA0\x80"), "\\xED\\xA0\\x80");      // a UTF-16 surrogate
    EXPECT_EQ(io::printable("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
    EXPECT_EQ(io::printable("\xF5\x80"), "\\xF5\\x80");
    EXPECT_EQ(io::printable("end \xE2\x82"), "end \\xE2\\x82");       // cut short
    EXPECT_EQ(io::printable("\xE2\x82 \xE2\x82\xAC"), "\\xE2\\x82 \xE2\x82\xAC");
}

TEST(text, json_syntax_errors_say_what_and_where_without_the_files_bytes) {
    const auto err = [](const std::string& json, std::size_t offset = 0) {
        return io::json_syntax_error(json.data(), json.size(), offset, "glTF JSON");
    };
    EXPECT_EQ(err(R"({"asset": {"version": "2.0"}, "a": [1, 2.5, true, null]})"), "");
    // The issue's case: a byte flipped inside a name. Byte 14 is the 0xBF.
    const std::string bad_key = "{\"asset\": {\"\x63o\xBF\": 1}}";
    ASSERT_EQ(static_cast<unsigned char>(bad_key[14]), 0xBF);
    EXPECT_EQ(err(bad_key), "the glTF JSON is not valid at byte 14 (a name is not valid UTF-8)");
    // Counted from the start of the file: in a GLB the JSON starts at byte 20.
    EXPECT_EQ(err(bad_key, 20), "the glTF JSON is not valid at byte 34 (a name is not valid UTF-8)");
    const std::string bad_value = "{\"uri\": \"a\xFF.png\"}";
    ASSERT_EQ(static_cast<unsigned char>(bad_value[10]), 0xFF);
    EXPECT_EQ(err(bad_value), "the glTF JSON is not valid at byte 10 (a string is not valid UTF-8)");
    EXPECT_EQ(err("{\"uri\": \"a\nb\"}"),
              "the glTF JSON is not valid at byte 10 (a string holds a control character)");
    EXPECT_EQ(err("{\"a\" 1}"), "the glTF JSON is not valid at byte 5 (a ':' should follow a name)");
    EXPECT_EQ(err("{\"a\": 1 \"b\": 2}"),
              "the glTF JSON is not valid at byte 8 (a ',' or '}' should come next)");
    EXPECT_EQ(err("[1, 2 3]"), "the glTF JSON is not valid at byte 6 (a ',' or ']' should come next)");
    EXPECT_EQ(err("{\"a\": -x}"), "the glTF JSON is not valid at byte 7 (a number is malformed)");
    EXPECT_EQ(err("{\"a\": \"\\q\"}"),
              "the glTF JSON is not valid at byte 8 (a string has a bad escape sequence)");
    EXPECT_EQ(err("{\"a\": [1, "), "the glTF JSON is not valid at byte 10 (the text ends too early)");
    EXPECT_EQ(err("{\"a\": tru}"),
              "the glTF JSON is not valid at byte 9 (a value is not a number, string, true, "
              "false or null)");
    // Whatever it says, it is printable and never quotes the file.
    const std::string e = err("{\"\x1B[2J\xBF\": 1}");
    EXPECT_EQ(io::printable(e), e);
    EXPECT_EQ(e.find('\x1B'), std::string::npos);
    EXPECT_EQ(e.find("json.exception"), std::string::npos);
}

}  // namespace
}  // namespace texstitch
