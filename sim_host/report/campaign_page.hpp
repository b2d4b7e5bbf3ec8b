#pragma once
#include <string>
#include <vector>

namespace report {

// JSON-line files (one SITL --json object a line, as --batch --json writes them) to the
// campaign page: the success table and the histograms of touchdown errors and times, per
// condition. Each line goes in as a string the page parses on its own, so a broken line is
// named on the page and loses only itself; blank lines are skipped.
std::string campaign_page_data(const std::vector<std::string>& files, const std::vector<std::string>& texts);

bool write_campaign_page(const std::vector<std::string>& jsonl_paths, const std::string& html_path, std::string& error);

}  // namespace report
