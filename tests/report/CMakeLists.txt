# Reports: JSON, Markdown, CSV, atomic writes, figures (synthetic runs, no simulator);
# Monte Carlo reports (links snarc::sim for summarize()).
snarc_add_test(test_report_json SOURCES test_indices_json.cpp LIBS snarc::report)
snarc_add_test(test_report_markdown SOURCES test_markdown_table.cpp LIBS snarc::report)
snarc_add_test(test_report_csv SOURCES test_series_csv.cpp LIBS snarc::report)
snarc_add_test(test_report_atomic SOURCES test_atomic_write.cpp LIBS snarc::report)
snarc_add_test(test_report_figures SOURCES test_figures.cpp LIBS snarc::report)
snarc_add_test(test_report_montecarlo SOURCES test_montecarlo_report.cpp LIBS snarc::report snarc::sim)
