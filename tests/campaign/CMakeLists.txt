# The campaign module: the campaign file, names, merged tables, partition; and gouge-campaign end
# to end on its miniature campaign (local pool, stop and continue, extension, MPI ranks, the
# figures and the report made from it).
gouge_add_test(test_campaign SOURCES test_campaign.cpp LIBS gouge::campaign)
if(TARGET gouge-campaign)
  set(mpirun)
  if(GOUGE_HAVE_MPI AND MPIEXEC_EXECUTABLE)
    set(mpirun "${MPIEXEC_EXECUTABLE}")
  endif()
  # the figures and the report of the miniature campaign, when the figure programs are built
  set(report)
  if(TARGET fig05_avalanche)
    set(report --report "${PROJECT_SOURCE_DIR}/scripts/report" "${PROJECT_BINARY_DIR}")
  endif()
  # under the sanitizers (40 times slower) a shorter campaign, without the report (tests/figures
  # and tests/report run the report's programs there)
  if(CMAKE_CXX_FLAGS MATCHES "sanitize")
    set(report --strain 0.1)
  endif()
  add_test(NAME programs:gouge_campaign
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_campaign.py"
            $<TARGET_FILE:gouge-campaign> "${CMAKE_CURRENT_BINARY_DIR}/campaign_check" ${mpirun} ${report})
  set_tests_properties(programs:gouge_campaign PROPERTIES TIMEOUT 600 COST 90)
endif()
