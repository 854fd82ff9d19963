# io: a leaf library of file input and output and of values written as text, shared by robot/, scenes/ and the
# command line: atomic writes, bounded reads, checksums, the number grammar of joint values. Nothing of the project below it.
add_library(robosandbox_io STATIC
  atomic_file.cpp
  folder_lock.cpp
  bounded_read.cpp
  value_expression.cpp
  checksum.cpp
  located_error.cpp
  text_format.cpp
)
add_library(robosandbox::io ALIAS robosandbox_io)
target_include_directories(robosandbox_io PUBLIC ${PROJECT_SOURCE_DIR})
robosandbox_warnings(robosandbox_io)
