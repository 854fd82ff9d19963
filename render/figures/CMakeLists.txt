# render/figures: images composed from renders: Fig. 1 (the robot at several configurations from one camera that
# frames its workspace, which runs FK), contact sheets with captions set by cairo, and label previews.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(robosandbox_figures STATIC
  caption_text.cpp
  contact_sheet.cpp
  label_preview.cpp
  figure.cpp
)
add_library(robosandbox::figures ALIAS robosandbox_figures)
target_link_libraries(robosandbox_figures PUBLIC robosandbox::render robosandbox::image PRIVATE PkgConfig::CAIRO)
robosandbox_warnings(robosandbox_figures)
