# plot: PNG charts drawn with cairo (axes, ticks, labels, scatter, lines, log scales) for the workspace plots and
# the scenes' plots. A leaf: images and files only, nothing of the robot or the simulation.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(robosandbox_plot STATIC chart.cpp)
add_library(robosandbox::plot ALIAS robosandbox_plot)
target_include_directories(robosandbox_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_plot PUBLIC Eigen3::Eigen PRIVATE PkgConfig::CAIRO robosandbox::io robosandbox::image)
robosandbox_warnings(robosandbox_plot)
