# Defines the imported target PkgConfig::KDL where orocos-kdl and kdl_parser are installed (a benchmark and
# test-only dependency), and nothing where they are not.
# Debian's kdl_parser.pc requires urdf.pc, which requires a pluginlib.pc that no Debian package ships, so when
# pkg-config cannot resolve kdl_parser, the library and its header are found directly beside orocos-kdl.
if(NOT TARGET PkgConfig::KDL)
  pkg_check_modules(KDL QUIET IMPORTED_TARGET GLOBAL orocos-kdl kdl_parser)
  if(NOT TARGET PkgConfig::KDL)
    pkg_check_modules(OROCOS_KDL QUIET IMPORTED_TARGET GLOBAL orocos-kdl)
    pkg_check_modules(KDL_URDFDOM QUIET IMPORTED_TARGET GLOBAL urdfdom tinyxml tinyxml2)
    find_library(KDL_PARSER_LIBRARY kdl_parser)
    find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
  endif()
  if(NOT TARGET PkgConfig::KDL AND OROCOS_KDL_FOUND AND KDL_URDFDOM_FOUND AND KDL_PARSER_LIBRARY
      AND KDL_PARSER_INCLUDE_DIR)
    add_library(PkgConfig::KDL INTERFACE IMPORTED GLOBAL)
    target_include_directories(PkgConfig::KDL INTERFACE ${KDL_PARSER_INCLUDE_DIR})
    target_link_libraries(PkgConfig::KDL INTERFACE ${KDL_PARSER_LIBRARY} PkgConfig::OROCOS_KDL
      PkgConfig::KDL_URDFDOM)
  endif()
endif()
