// libFuzzer: the project parser. Any bytes must parse or be refused with one line naming the
// file; a project that parses must save and parse again to the same project, field by field (a
// field the writer dropped or the reader misread would show here; comparing the saved JSON with
// itself would not).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "texstitch/io/project.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace texstitch;
    const std::string text(reinterpret_cast<const char*>(data), size);
    io::Project p;
    std::vector<std::string> warnings;
    const std::string e = io::parse_project(text, "fuzz.json", "/fuzz", &p, &warnings);
    if (!e.empty()) {
        if (e.rfind("fuzz.json", 0) != 0 || e.find('\n') != std::string::npos) std::abort();
        return 0;
    }
    const std::string saved = io::project_to_json(p);
    io::Project again;
    if (!io::parse_project(saved, "fuzz.json", "/fuzz", &again, &warnings).empty()) std::abort();
    if (!(again == p)) std::abort();
    if (io::project_to_json(again) != saved) std::abort();
    return 0;
}
