# image: images in memory, their PNG files (libpng, with libdeflate compressing the image data) and texture
# images (PNG, JPEG through libjpeg). A leaf:
# the renderer, the figures and the plots share it.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

find_package(JPEG REQUIRED)  # texture images
add_library(robosandbox_image STATIC png.cpp texture_image.cpp)
add_library(robosandbox::image ALIAS robosandbox_image)
target_include_directories(robosandbox_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_image PRIVATE PkgConfig::LIBPNG PkgConfig::LIBDEFLATE JPEG::JPEG)
robosandbox_warnings(robosandbox_image)

# videos (H.264 in MP4 through libavcodec, libavformat and libswscale): a target of their own, so that only what
# writes videos links FFmpeg
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
add_library(robosandbox_video STATIC video.cpp)
add_library(robosandbox::video ALIAS robosandbox_video)
target_include_directories(robosandbox_video PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_video PUBLIC robosandbox::image PRIVATE PkgConfig::LIBAV)
robosandbox_warnings(robosandbox_video)
