#include "sim_host/report/csv_table.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace report {

namespace {

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    size_t start = 0;
    for (;;) {
        const size_t comma = line.find(',', start);
        out.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) return out;
        start = comma + 1;
    }
}

bool digits(const std::string& s, size_t& i) {
    const size_t from = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i > from;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
    for (size_t k = 0; k < header.size(); ++k) {
        if (header[k] == name) return static_cast<int>(k);
    }
    return -1;
}

bool read_csv(const std::string& path, CsvTable& out, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot read '" + path + "': " + std::strerror(errno);
        return false;
    }
    std::stringstream text;
    text << in.rdbuf();
    const std::string all = text.str();
    size_t start = 0;
    size_t line_no = 0;
    while (start < all.size()) {
        const size_t end = all.find('\n', start);
        if (end == std::string::npos) break;  // a last line without its newline: cut short
        std::string line = all.substr(start, end - start);
        start = end + 1;
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line_no == 1) {
            out.header = split(line);
            continue;
        }
        std::vector<std::string> fields = split(line);
        if (fields.size() != out.header.size()) {
            error = path + ":" + std::to_string(line_no) + ": " + std::to_string(fields.size()) + " fields, the header has " +
                    std::to_string(out.header.size());
            return false;
        }
        out.rows.push_back(std::move(fields));
    }
    if (out.header.empty()) {
        error = "'" + path + "' has no header line";
        return false;
    }
    return true;
}

std::string json_number(const std::string& s) {
    // JSON's grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    size_t i = 0;
    if (i < s.size() && s[i] == '-') ++i;
    if (i < s.size() && s[i] == '0') {
        ++i;
    } else if (!digits(s, i)) {
        return "null";
    }
    if (i < s.size() && s[i] == '.') {
        ++i;
        if (!digits(s, i)) return "null";
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (!digits(s, i)) return "null";
    }
    return i == s.size() ? s : "null";
}

}  // namespace report
