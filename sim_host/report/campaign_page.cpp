#include "sim_host/report/campaign_page.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim_host/report/page_template.hpp"
#include "sim_host/sitl/run_result.hpp"

namespace report {

std::string campaign_page_data(const std::vector<std::string>& files, const std::vector<std::string>& texts) {
    std::string out = "{\"kind\":\"campaign\",\"sources\":[";
    for (size_t f = 0; f < files.size() && f < texts.size(); ++f) {
        std::string lines, numbers;
        std::istringstream in(texts[f]);
        std::string line;
        for (size_t n = 1; std::getline(in, line); ++n) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.find_first_not_of(" \t") == std::string::npos) continue;
            lines += (lines.empty() ? "" : ",") + sitl::json_string(line);
            numbers += (numbers.empty() ? "" : ",") + std::to_string(n);
        }
        out += f ? ",{\"file\":" : "{\"file\":";
        out += sitl::json_string(files[f]);
        out += ",\"lines\":[";
        out += lines;
        out += "],\"numbers\":[";
        out += numbers;
        out += "]}";
    }
    return out + "]}";
}

bool write_campaign_page(const std::vector<std::string>& jsonl_paths, const std::string& html_path, std::string& error) {
    if (!page_template_available()) {
        error =
            "this build has no report page (node_modules missing at configure time: run scripts/install-deps.sh and "
            "configure again)";
        return false;
    }
    std::vector<std::string> texts;
    for (const std::string& path : jsonl_paths) {
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            error = "cannot read '" + path + "': " + std::strerror(errno);
            return false;
        }
        std::stringstream text;
        text << in.rdbuf();
        texts.push_back(text.str());
    }
    return write_text_file(html_path, page_with_data(campaign_page_data(jsonl_paths, texts)), error);
}

}  // namespace report
