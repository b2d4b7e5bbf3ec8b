#pragma once
#include <cstddef>
#include <string>

namespace report {

// The report page's template, made at build time by inline_page.py (three.js, uPlot and the
// page's scripts inlined): an array of pieces, joined once on use. Empty (no pieces) when the
// build found no node_modules: then no page can be written.
extern const char* const kPageChunks[];
extern const size_t kPageChunkCount;

bool page_template_available();

// The page with `data_json` (one JSON object, its "kind" naming the page) in its data script.
// Every '<' in it is written as \u003c, so no string in the data can end the script early.
std::string page_with_data(const std::string& data_json);

// Writes text to a file; false with the reason.
bool write_text_file(const std::string& path, const std::string& text, std::string& error);

}  // namespace report
