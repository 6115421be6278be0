#include "texstitch/io/text.h"

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace texstitch::io {

namespace {

// Length of the well-formed UTF-8 sequence at s[i] (1 to 4), or 0 if there is none.
std::size_t utf8_sequence(const std::string& s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = b(i);
    if (c < 0x80) return 1;
    std::size_t n;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        if (c == 0xE0) lo = 0xA0;  // overlong
        if (c == 0xED) hi = 0x9F;  // surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        if (c == 0xF0) lo = 0x90;  // overlong
        if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
        return 0;
    }
    if (i + n > s.size()) return 0;
    if (b(i + 1) < lo || b(i + 1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k)
        if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
    return n;
}

// Accepts everything; remembers the first syntax error.
struct SyntaxCheck : nlohmann::json_sax<nlohmann::json> {
    std::size_t position = 0;
    std::size_t token_size = 0;  // bytes of the token being read (never printed)
    std::string message;
    bool failed = false;
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override { return true; }
    bool key(string_t&) override { return true; }
    bool end_object() override { return true; }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t pos, const std::string& last_token,
                     const nlohmann::detail::exception& ex) override {
        failed = true;
        position = pos;
        token_size = last_token.size();
        message = ex.what();
        return false;
    }
};

bool has(const std::string& s, const char* part) {
    return s.find(part) != std::string::npos;
}

// nlohmann's message ("... while parsing object key - invalid string: ill-formed UTF-8 byte;
// last read: '<the file's bytes>'") in plain words, without the bytes.
std::string plain_reason(const std::string& m) {
    const bool key = has(m, "while parsing object key");
    const std::string subject = key ? "a name" : "a string";
    if (has(m, "ill-formed UTF-8")) return subject + " is not valid UTF-8";
    if (has(m, "control character")) return subject + " holds a control character";
    if (has(m, "missing closing quote")) return subject + " is not closed";
    if (has(m, "after backslash") || has(m, "\\u'") || has(m, "surrogate"))
        return subject + " has a bad escape sequence";
    if (has(m, "number overflow")) return "a number is too large";
    if (has(m, "invalid number")) return "a number is malformed";
    if (has(m, "invalid literal")) return "a value is not a number, string, true, false or null";
    if (has(m, "unexpected end of input")) return "the text ends too early";
    if (has(m, "while parsing object separator")) return "a ':' should follow a name";
    if (key) return "a name in quotes should come next";
    if (has(m, "while parsing object")) return "a ',' or '}' should come next";
    if (has(m, "while parsing array")) return "a ',' or ']' should come next";
    if (has(m, "while parsing value")) return "a value should come next";
    return "the text is not JSON";
}

}  // namespace

std::string printable(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const std::size_t n = utf8_sequence(text, i);
        if (n == 0 || c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", c);
            out += buf;
            ++i;
        } else {
            out.append(text, i, n);
            i += n;
        }
    }
    return out;
}

std::string json_syntax_error(const char* json, std::size_t n, std::size_t file_offset,
                              const std::string& what) {
    SyntaxCheck check;
    nlohmann::json::sax_parse(json, json + n, &check);
    if (!check.failed) return {};
    // nlohmann counts the bytes it read. A token that cannot be one (a bad string, number or
    // literal) is wrong at the last byte read; a good token in the wrong place, or a number too
    // large, is wrong where it starts; a text cut short, at its end.
    const std::string& m = check.message;
    std::size_t at;
    if (has(m, "unexpected end of input"))
        at = n;
    else if (has(m, "invalid") || has(m, "ill-formed") || has(m, "control character") ||
             has(m, "missing closing quote"))
        at = check.position > 0 ? check.position - 1 : 0;
    else
        at = check.position > check.token_size ? check.position - check.token_size : 0;
    at = file_offset + std::min(at, n);
    return "the " + what + " is not valid at byte " + std::to_string(at) + " (" +
           plain_reason(check.message) + ")";
}

}  // namespace texstitch::io
