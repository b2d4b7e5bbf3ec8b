#pragma once
#include <functional>
#include <string>
#include <vector>

namespace report {

// A CSV file as text fields (the SITL's --log: a header line, then plain comma-separated
// numbers, no quoting). Fields stay text: the page gets the very digits the log holds.
struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    // The column's index, or -1 when the header has no such name.
    int column(const std::string& name) const;
};

// Reads the whole file, keeping the columns `keep` accepts by name (all without it: a full
// mission's log is 24 MB, of which a page needs a third); false with the reason when it cannot
// be read, has no header, or a row has a different number of fields than the header (a log cut
// short keeps its whole rows: only a last line without its newline is dropped).
using ColumnFilter = std::function<bool(const std::string& name)>;
bool read_csv(const std::string& path, CsvTable& out, std::string& error, const ColumnFilter& keep = nullptr);

// A field as a JSON number: the text itself when it is one, else null (empty, nan, inf).
std::string json_number(const std::string& s);

}  // namespace report
