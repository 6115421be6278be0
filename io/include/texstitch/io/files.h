// texstitch io: small file helpers shared by the loaders and writers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace texstitch::io {

// Reads a whole file; returns "" or "NAME: reason".
std::string read_file(const std::string& path, std::vector<std::uint8_t>* out,
                      std::uint64_t max_bytes = 2ull << 30);

// Writes bytes to a temporary file in the same directory and renames it over `path`.
std::string write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

// A unique temporary path beside `path` that keeps its extension ("dir/.name.tmp-1234-1.png").
std::string temp_path_beside(const std::string& path);

// Same file (after resolving links), for refusing to write over inputs.
bool same_file(const std::string& a, const std::string& b);

// A glTF uri's percent-escapes decoded ("my%20file.png" -> "my file.png"); others kept.
std::string uri_decode(const std::string& uri);

std::string file_name(const std::string& path);        // "dir/a.png" -> "a.png"
std::string lower_extension(const std::string& path);  // ".png"

}  // namespace texstitch::io
