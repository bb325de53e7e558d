vtr_library(vtr_report html_report.cc registration_figures.cc report_figure.cc run_report.cc
  sweep_report.cc)
target_link_libraries(vtr_report PUBLIC vtr_engine vtr_sweep PRIVATE vtr_plot)
