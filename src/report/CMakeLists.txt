# Reports of a comparison (snarc::report): indices as JSON and Markdown, series as CSV,
# Monte Carlo summaries (JSON, Markdown, per-run CSV),
# figures through gnuplot (run as an external program when it is on PATH), atomic writes.
add_library(snarc_report STATIC
  format.cpp
  json_writer.cpp
  indices_json.cpp
  montecarlo_report.cpp
  sweep_report.cpp
  paired_report.cpp
  markdown_table.cpp
  series_csv.cpp
  series_columns.cpp  # per-joint column names (joint names from the model)
  atomic_write.cpp
  gnuplot.cpp
  figure_run.cpp
  figure_overlay.cpp
  figure_terms.cpp
  figures.cpp
  html_page.cpp       # shared by the report.html pages
  html_report.cpp
  montecarlo_html.cpp
  sweep_html.cpp
  tune_html.cpp
  tune_report.cpp
  stdout_table.cpp)
add_library(snarc::report ALIAS snarc_report)
target_include_directories(snarc_report PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_features(snarc_report PUBLIC cxx_std_20)
# The scenario header includes core and plant headers.
target_link_libraries(snarc_report PUBLIC snarc::core snarc::plant)
find_package(Threads REQUIRED)  # figures: several gnuplot processes at once (figures.cpp)
target_link_libraries(snarc_report PRIVATE Threads::Threads)
snarc_set_warnings(snarc_report)
