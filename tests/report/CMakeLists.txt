# Reports: JSON, Markdown, CSV, atomic writes, figures (synthetic runs, no simulator);
# Monte Carlo reports (links snarc::sim for summarize()).
snarc_add_test(test_report_json SOURCES test_indices_json.cpp LIBS snarc::report)
snarc_add_test(test_report_markdown SOURCES test_markdown_table.cpp LIBS snarc::report)
snarc_add_test(test_report_csv SOURCES test_series_csv.cpp LIBS snarc::report)
snarc_add_test(test_report_atomic SOURCES test_atomic_write.cpp LIBS snarc::report)
snarc_add_test(test_report_figures SOURCES test_figures.cpp LIBS snarc::report)
snarc_add_test(test_report_montecarlo SOURCES test_montecarlo_report.cpp LIBS snarc::report snarc::sim)
snarc_add_test(test_report_html SOURCES test_html_report.cpp LIBS snarc::report)

# report.html of a real output in headless Chromium (Debian chromium, python3-matplotlib).
find_program(SNARC_CHROMIUM chromium)
if(SNARC_CHROMIUM AND TARGET snarc AND Python3_EXECUTABLE)
  add_test(NAME report_html_chromium
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/html_in_chromium.py $<TARGET_FILE:snarc>
                   ${CMAKE_CURRENT_BINARY_DIR}/html_chromium)
  set_tests_properties(report_html_chromium PROPERTIES TIMEOUT 300)
endif()
# Reports for any joint count (stdout width, joint names, figures for N = 7, 8 controllers).
snarc_add_test(test_report_any_n SOURCES test_any_n.cpp LIBS snarc::report)
target_include_directories(test_report_any_n PRIVATE ${PROJECT_SOURCE_DIR}/src/report)
# terms.png: the rms of the terms of (10) per snarc controller.
snarc_add_test(test_report_terms SOURCES test_figure_terms.cpp LIBS snarc::report)
target_include_directories(test_report_terms PRIVATE ${PROJECT_SOURCE_DIR}/src/report)
# report.html of montecarlo, sweep and tune outputs against their JSON.
snarc_add_test(test_report_study_html SOURCES test_study_html.cpp LIBS snarc::report)
# The figures' point bound: a minimum and a maximum per pixel column, magnified panels clipped.
snarc_add_test(test_report_figure_points SOURCES test_figure_points.cpp LIBS snarc::report)
target_include_directories(test_report_figure_points PRIVATE ${PROJECT_SOURCE_DIR}/src/report)
