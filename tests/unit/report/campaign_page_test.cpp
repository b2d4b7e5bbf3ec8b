#include "sim_host/report/campaign_page.hpp"

#include <gtest/gtest.h>

namespace {

TEST(CampaignPageData, EachLineAStringWithItsLineNumberBlankLinesSkipped) {
    const std::string d = report::campaign_page_data({"a.jsonl", "b.jsonl"}, {"{\"seed\":1}\n\n{\"seed\":2}\r\n", "{broken\n"});
    EXPECT_EQ(d,
              "{\"kind\":\"campaign\",\"sources\":["
              "{\"file\":\"a.jsonl\",\"lines\":[\"{\\\"seed\\\":1}\",\"{\\\"seed\\\":2}\"],\"numbers\":[1,3]},"
              "{\"file\":\"b.jsonl\",\"lines\":[\"{broken\"],\"numbers\":[1]}]}");
}

TEST(CampaignPage, AMissingFileIsAnErrorNamingIt) {
    std::string error;
    EXPECT_FALSE(report::write_campaign_page({"/nonexistent/runs.jsonl"}, ::testing::TempDir() + "c.html", error));
    EXPECT_NE(error.find("/nonexistent/runs.jsonl"), std::string::npos) << error;
}

}  // namespace
