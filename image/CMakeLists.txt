# image: images in memory and their PNG files (libpng, with libdeflate compressing the image data). A leaf:
# the renderer, the figures and the plots share it.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

add_library(robosandbox_image STATIC png.cpp)
add_library(robosandbox::image ALIAS robosandbox_image)
target_include_directories(robosandbox_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_image PRIVATE PkgConfig::LIBPNG PkgConfig::LIBDEFLATE)
robosandbox_warnings(robosandbox_image)
