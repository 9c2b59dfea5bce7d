# A compile-fail test (fmt's test/compile-error-test): compiles one source with -fsyntax-only and
# checks the outcome.
#   cmake -DCXX=COMPILER -DSOURCE=FILE -DINCLUDES="DIR|DIR..." [-DIMPLICIT="DIR|..."] [-DCONCEPT=NAME -DDETAIL=TEXT] -P check.cmake
# Without CONCEPT the source must compile (the control). With it, the source must fail to compile,
# and the compiler's message must name the concept (as "NAME<") and contain DETAIL (what is
# missing), so that the test fails for that reason only and not for, say, a missing header.
# (the compiler's own directories, IMPLICIT, are left out: -I/usr/include breaks #include_next)
string(REPLACE "|" ";" dirs "${INCLUDES}")
string(REPLACE "|" ";" implicit "${IMPLICIT}")
list(REMOVE_DUPLICATES dirs)
if(implicit)
  list(REMOVE_ITEM dirs ${implicit})
endif()
set(flags)
foreach(dir IN LISTS dirs)
  if(dir)
    list(APPEND flags "-I${dir}")
  endif()
endforeach()
execute_process(COMMAND "${CXX}" -std=c++20 -fsyntax-only ${flags} "${SOURCE}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
get_filename_component(name "${SOURCE}" NAME)
if(NOT CONCEPT)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} must compile (it is the control of the compile-fail tests):\n${out}")
  endif()
  message(STATUS "${name} compiles")
  return()
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "${name} compiled, but it must fail with ${CONCEPT} not satisfied")
endif()
string(FIND "${out}" "${CONCEPT}<" at_concept)
string(FIND "${out}" "${DETAIL}" at_detail)
if(at_concept EQUAL -1 OR at_detail EQUAL -1 OR out MATCHES "No such file|file not found")
  message(FATAL_ERROR "${name} failed to compile, but not with ${CONCEPT} naming '${DETAIL}':\n${out}")
endif()
message(STATUS "${name} fails to compile as it should: ${CONCEPT} not satisfied, '${DETAIL}'")
