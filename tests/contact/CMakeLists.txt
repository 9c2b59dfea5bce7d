gouge_add_test(test_contact SOURCES test_contact.cpp LIBS gouge::core)
gouge_add_test(test_check_law SOURCES test_check_law.cpp LIBS gouge::core)

# Compile-fail tests (compile_fail/check.cmake): each misuse of the law API must fail to compile
# with the concept's name and what is missing in the message; control.cpp, with the same includes,
# must compile.
set(gouge_cf_includes
  "$<JOIN:$<TARGET_PROPERTY:gouge_core,INTERFACE_INCLUDE_DIRECTORIES>;$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>;$<TARGET_PROPERTY:fmt::fmt,INTERFACE_INCLUDE_DIRECTORIES>;$<TARGET_PROPERTY:Boost::headers,INTERFACE_INCLUDE_DIRECTORIES>,|>")
string(REPLACE ";" "|" gouge_cf_implicit "${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES}")
foreach(cf IN ITEMS "control||" "no_history|ContactLaw|History" "non_const_evaluate|ContactLaw|law.evaluate(in, h)"
                    "no_stiffness_bound|ContactLaw|stiffness_bound()" "normal_without_energy|NormalPart|energy(in)")
  string(REPLACE "|" ";" cf "${cf}")
  list(GET cf 0 cf_name)
  list(GET cf 1 cf_concept)
  list(GET cf 2 cf_detail)
  add_test(NAME contact:compile_fail:${cf_name}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/${cf_name}.cpp"
            "-DINCLUDES=${gouge_cf_includes}" "-DIMPLICIT=${gouge_cf_implicit}" "-DCONCEPT=${cf_concept}" "-DDETAIL=${cf_detail}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/check.cmake")
  set_tests_properties(contact:compile_fail:${cf_name} PROPERTIES TIMEOUT 120 LABELS compile_fail)
endforeach()
