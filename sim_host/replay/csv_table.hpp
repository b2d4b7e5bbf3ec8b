#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace replay {

// A CSV file read one row at a time, columns found by their header name.
class CsvReader {
public:
    bool open(const std::string& path, std::string& error);
    ~CsvReader();
    // -1 when the header has no such column.
    int column(const std::string& name) const;
    bool next();  // false at the end
    const std::string& field(int column) const;
    bool empty(int column) const { return field(column).empty(); }
    double number(int column) const;
    unsigned long long integer(int column) const;
    long row() const { return row_; }

private:
    std::FILE* file_ = nullptr;
    std::vector<std::string> header_;
    std::vector<std::string> fields_;
    std::string line_;
    long row_ = 0;
};

}  // namespace replay
