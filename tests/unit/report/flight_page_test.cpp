#include "sim_host/report/flight_page.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "sim_host/report/page_template.hpp"

namespace {

report::CsvTable log_of(size_t rows) {
    report::CsvTable t;
    t.header = {"t_s", "phase", "z", "sonar_m", "platform_x", "platform_y", "platform_z", "wp1_x", "wp1_y", "wp1_z"};
    for (size_t k = 0; k < rows; ++k) {
        const int phase = k < rows / 2 ? 1 : 3;  // takeoff, then waypoints
        t.rows.push_back({std::to_string(0.004 * static_cast<double>(k + 1)), std::to_string(phase), "-1.5", "nan",
                          "0.5", "100.25", "-1.1", "35.00", "60.00", "-8.00"});
    }
    return t;
}

TEST(FlightPageData, PhasesFromEveryRowWithTheirNames) {
    const std::string d = report::flight_page_data(log_of(10), "{\"seed\":1}", "run.csv");
    EXPECT_NE(d.find("\"phases\":[{\"name\":\"takeoff\",\"start_s\":0.004000,\"end_s\":0.024000},"
                     "{\"name\":\"waypoints\",\"start_s\":0.024000,\"end_s\":0.040000}]"),
              std::string::npos)
        << d;
    EXPECT_NE(d.find("\"waypoints\":[[35.00,60.00,-8.00]]"), std::string::npos) << d;
    EXPECT_NE(d.find("\"platform\":[0.5,100.25,-1.1]"), std::string::npos) << d;
    EXPECT_NE(d.find("\"sonar_m\":[null,null"), std::string::npos) << d;  // nan: no reading
    EXPECT_NE(d.find("\"summary_text\":\"{\\\"seed\\\":1}\""), std::string::npos) << d;
}

TEST(FlightPageData, AtMostTheSampleLimitEveryStrideThRow) {
    const size_t rows = 2 * report::kMaxFlightSamples + 1;
    const std::string d = report::flight_page_data(log_of(rows), "{}", "run.csv");
    EXPECT_NE(d.find("\"rows\":" + std::to_string(rows) + ",\"stride\":3"), std::string::npos);
    const size_t from = d.find("\"z\":[");
    const size_t to = d.find(']', from);
    const std::string z = d.substr(from, to - from);
    EXPECT_EQ(static_cast<size_t>(std::count(z.begin(), z.end(), ',')) + 1, (rows + 2) / 3);
}

TEST(PageTemplate, NoStringInTheDataCanEndItsScript) {
    const std::string page = report::page_with_data("{\"s\":\"</script><script>alert(1)\"}");
    EXPECT_EQ(page.find("</script><script>alert"), std::string::npos);
    if (report::page_template_available()) {
        EXPECT_NE(page.find("\\u003c/script>\\u003cscript>alert(1)"), std::string::npos);
    }
}

}  // namespace
