dc_add_test(report_tests SOURCES csv_table_test.cpp flight_page_test.cpp campaign_page_test.cpp LIBS dc_report)
