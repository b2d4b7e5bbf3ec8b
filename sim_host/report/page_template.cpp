#include "sim_host/report/page_template.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace report {

namespace {
const char* const kDataMark = "@DC_DATA@";
}

bool page_template_available() { return kPageChunkCount > 0; }

std::string page_with_data(const std::string& data_json) {
    std::string page;
    for (size_t k = 0; k < kPageChunkCount; ++k) page += kPageChunks[k];
    std::string data;
    data.reserve(data_json.size());
    for (char c : data_json) {
        // '<' only occurs inside JSON strings, where \u003c means the same character.
        if (c == '<') {
            data += "\\u003c";
        } else {
            data += c;
        }
    }
    const size_t at = page.find(kDataMark);
    if (at != std::string::npos) page.replace(at, std::strlen(kDataMark), data);
    return page;
}

bool write_text_file(const std::string& path, const std::string& text, std::string& error) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) {
        error = "cannot write '" + path + "': " + std::strerror(errno);
        return false;
    }
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) {
        error = "cannot write '" + path + "': " + std::strerror(errno);
        return false;
    }
    return true;
}

}  // namespace report
