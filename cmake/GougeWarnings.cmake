# gouge_warnings: the strict warning set used for everything the project builds itself.
# It is a build-only interface target: it never leaks into the installed package.
add_library(gouge_warnings INTERFACE)
target_compile_options(gouge_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
  -Wcast-align -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough -Wmisleading-indentation
  $<$<CXX_COMPILER_ID:GNU>:-Wduplicated-cond -Wduplicated-branches -Wlogical-op -Wuseless-cast>
  $<$<BOOL:${GOUGE_WERROR}>:-Werror>)
