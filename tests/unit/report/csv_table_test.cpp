#include "sim_host/report/csv_table.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace {

// One file per test and process: ctest runs the tests of this file in parallel, and a shared
// name let one test read what another was writing.
std::string write_temp(const std::string& text) {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string path = ::testing::TempDir() + "report_csv_" + test->name() + "_" + std::to_string(::getpid()) + ".csv";
    std::ofstream(path) << text;
    return path;
}

TEST(JsonNumber, KeepsTheLogsDigitsAndNullsWhatJsonCannotHold) {
    EXPECT_EQ(report::json_number("12.3400"), "12.3400");
    EXPECT_EQ(report::json_number("-0.0001"), "-0.0001");
    EXPECT_EQ(report::json_number("1e-05"), "1e-05");
    EXPECT_EQ(report::json_number("0"), "0");
    for (const char* bad : {"", "nan", "-nan", "inf", "+1", ".5", "5.", "012", "1e", "0x1A", "1,2"}) {
        EXPECT_EQ(report::json_number(bad), "null") << bad;
    }
}

TEST(ReadCsv, ColumnsByNameAndACutLastLineDropped) {
    report::CsvTable t;
    std::string error;
    ASSERT_TRUE(report::read_csv(write_temp("t_s,x\n0.004,1\n0.008,2\n0.012,"), t, error)) << error;
    EXPECT_EQ(t.column("x"), 1);
    EXPECT_EQ(t.column("nope"), -1);
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[1][1], "2");
}

TEST(ReadCsv, KeepsOnlyTheColumnsAskedFor) {
    report::CsvTable t;
    std::string error;
    const auto keep = [](const std::string& name) { return name != "x"; };
    ASSERT_TRUE(report::read_csv(write_temp("t_s,x,y\n0.004,1,2\n"), t, error, keep)) << error;
    EXPECT_EQ(t.header, (std::vector<std::string>{"t_s", "y"}));
    EXPECT_EQ(t.rows[0], (std::vector<std::string>{"0.004", "2"}));
}

TEST(ReadCsv, ARowOfTheWrongWidthIsAnErrorNamingItsLine) {
    report::CsvTable t;
    std::string error;
    EXPECT_FALSE(report::read_csv(write_temp("t_s,x\n0.004,1\n0.008\n"), t, error));
    EXPECT_NE(error.find(":3: 1 fields, the header has 2"), std::string::npos) << error;
    EXPECT_FALSE(report::read_csv("/nonexistent/x.csv", t, error));
    EXPECT_NE(error.find("cannot read"), std::string::npos) << error;
}

}  // namespace
