// texstitch io: making text from a file fit for one line of a terminal or the editor's log.
#pragma once

#include <cstddef>
#include <string>

namespace texstitch::io {

// `text` as valid UTF-8 on one line: well-formed UTF-8 sequences are kept; every control byte
// (below 0x20, and 0x7F) and every byte that is not part of a well-formed sequence (overlong
// forms, surrogates, code points above U+10FFFF, stray continuation bytes, a sequence cut
// short) becomes "\xNN". Every message texstitch prints or logs passes through it.
std::string printable(const std::string& text);

// If `json` (n bytes) is not well-formed JSON, says in plain words what is wrong and where:
// "the glTF JSON is not valid at byte 1943 (a name is not valid UTF-8)", where the byte is
// counted from the start of the file (`file_offset` is where the JSON starts in it) and
// `what` names the document ("glTF JSON"). Returns "" for well-formed JSON. Never quotes the
// file's bytes.
std::string json_syntax_error(const char* json, std::size_t n, std::size_t file_offset,
                              const std::string& what);

}  // namespace texstitch::io
