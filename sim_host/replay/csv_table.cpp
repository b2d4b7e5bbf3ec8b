#include "sim_host/replay/csv_table.hpp"

#include <cstdlib>

namespace replay {
namespace {

bool read_line(std::FILE* f, std::string& out) {
    out.clear();
    int c;
    while ((c = std::fgetc(f)) != EOF && c != '\n') out.push_back(static_cast<char>(c));
    return c != EOF || !out.empty();
}

void split(const std::string& line, std::vector<std::string>& out) {
    out.clear();
    std::string cur;
    for (char c : line) {
        if (c == ',') {
            out.push_back(cur);
            cur.clear();
        } else if (c != '\r') {
            cur.push_back(c);
        }
    }
    out.push_back(cur);
}

const std::string kEmpty;

}  // namespace

bool CsvReader::open(const std::string& path, std::string& error) {
    file_ = std::fopen(path.c_str(), "r");
    if (file_ == nullptr) {
        error = "cannot open '" + path + "'";
        return false;
    }
    if (!read_line(file_, line_)) {
        error = "'" + path + "' is empty";
        return false;
    }
    split(line_, header_);
    return true;
}

CsvReader::~CsvReader() {
    if (file_ != nullptr) std::fclose(file_);
}

int CsvReader::column(const std::string& name) const {
    for (size_t i = 0; i < header_.size(); ++i) {
        if (header_[i] == name) return static_cast<int>(i);
    }
    return -1;
}

bool CsvReader::next() {
    if (!read_line(file_, line_)) return false;
    split(line_, fields_);
    ++row_;
    return true;
}

const std::string& CsvReader::field(int column) const {
    if (column < 0 || static_cast<size_t>(column) >= fields_.size()) return kEmpty;
    return fields_[static_cast<size_t>(column)];
}

double CsvReader::number(int column) const { return std::strtod(field(column).c_str(), nullptr); }

unsigned long long CsvReader::integer(int column) const { return std::strtoull(field(column).c_str(), nullptr, 10); }

}  // namespace replay
