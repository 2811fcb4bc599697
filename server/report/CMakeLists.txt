# `gda report`: the figures of a study (Tables II and III, Welch tests, workers)
# and the self-contained HTML + CSV folder they are written to.
add_library(gda_report STATIC approval.cc csv_file.cc report_figures.cc report_html.cc svg_plot.cc)
target_link_libraries(gda_report PUBLIC gda_store_learning gda_store gda_util Boost::headers nlohmann_json::nlohmann_json)
