# Plots for users (figures, reports): PLplot with its cairo driver, from Debian.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
vtr_library(vtr_plot heat_map.cc line_plot.cc plot_output.cc)
target_link_libraries(vtr_plot PRIVATE PkgConfig::PLPLOT)
