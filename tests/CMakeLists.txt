find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One shared Catch2 main, compiled once.
add_library(gouge_catch_main OBJECT main.cpp)
target_link_libraries(gouge_catch_main PUBLIC Catch2::Catch2)

# gouge_add_test(NAME SOURCES... LIBS... [COST C]): a Catch2 test program whose cases CTest
# discovers. Tests see the source and build trees as the string macros GOUGE_SOURCE_DIR and
# GOUGE_BINARY_DIR. Shared test helpers are included as "support/<name>.hpp" (tests/support/).
# COST (seconds, roughly) makes `ctest -j` start the program's cases first on a fresh build tree,
# which has no timings of earlier runs yet, so that a slow case does not start last.
function(gouge_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;LIBS" ${ARGN})
  set(cost)
  if(ARG_COST)
    set(cost COST ${ARG_COST})
  endif()
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:gouge_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 gouge_warnings ${ARG_LIBS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE
    GOUGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GOUGE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 300 ${cost})
endfunction()

foreach(module IN ITEMS geometry sample contact neighbor integrate boundary sim io stats experiment campaign programs figures report)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()

# The example programs run as tests too: each exits non-zero when its own check fails.
# custom_contact_law (a user's law on gouge::experiment): an 8x8 run, --resume, the [law] key's
# range and --help, and cohesion changing the stored energy (tests/package/check runs the same
# check on the copy built out of the tree against the installed package).
if(TARGET custom_contact_law)
  add_test(NAME examples:custom_contact_law
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/programs/check_custom_contact_law.py"
            $<TARGET_FILE:custom_contact_law> "${CMAKE_CURRENT_BINARY_DIR}/custom_contact_law")
  set_tests_properties(examples:custom_contact_law PROPERTIES TIMEOUT 120)
endif()
if(TARGET geometry_demo)
  add_test(NAME examples:geometry_demo
    COMMAND sh -c "$<TARGET_FILE:geometry_demo> --out '${CMAKE_CURRENT_BINARY_DIR}/geometry_demo' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/examples/geometry_demo/plot.py' '${CMAKE_CURRENT_BINARY_DIR}/geometry_demo/geometry_overlap.json' '${CMAKE_CURRENT_BINARY_DIR}/geometry_demo/geometry_overlap.png' && test -s '${CMAKE_CURRENT_BINARY_DIR}/geometry_demo/geometry_overlap.png'")
endif()
