#include "sim_host/report/csv_table.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace report {

namespace {

// The fields of a line, those whose index `wanted` marks; the count of all of them.
size_t split(const std::string& line, const std::vector<bool>& wanted, std::vector<std::string>& out) {
    size_t start = 0;
    for (size_t k = 0;; ++k) {
        const size_t comma = line.find(',', start);
        if (k >= wanted.size() || wanted[k]) {
            out.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        }
        if (comma == std::string::npos) return k + 1;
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

bool read_csv(const std::string& path, CsvTable& out, std::string& error, const ColumnFilter& keep) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot read '" + path + "': " + std::strerror(errno);
        return false;
    }
    std::stringstream text;
    text << in.rdbuf();
    const std::string all = text.str();
    std::vector<bool> wanted;
    size_t columns = 0;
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
            std::vector<std::string> names;
            columns = split(line, wanted, names);
            for (const std::string& name : names) {
                wanted.push_back(!keep || keep(name));
                if (wanted.back()) out.header.push_back(name);
            }
            continue;
        }
        std::vector<std::string> fields;
        fields.reserve(out.header.size());
        const size_t count = split(line, wanted, fields);
        if (count != columns) {
            error = path + ":" + std::to_string(line_no) + ": " + std::to_string(count) + " fields, the header has " +
                    std::to_string(columns);
            return false;
        }
        out.rows.push_back(std::move(fields));
    }
    if (line_no == 0) {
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
