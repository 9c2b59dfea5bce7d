# The campaign module: the campaign file, names, merged tables, partition; and gouge-campaign end
# to end on its miniature campaign (local pool, stop and continue, extension, MPI ranks).
gouge_add_test(test_campaign SOURCES test_campaign.cpp LIBS gouge::campaign)
if(TARGET gouge-campaign)
  set(mpirun)
  if(GOUGE_HAVE_MPI AND MPIEXEC_EXECUTABLE)
    set(mpirun "${MPIEXEC_EXECUTABLE}")
  endif()
  add_test(NAME programs:gouge_campaign
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_campaign.py"
            $<TARGET_FILE:gouge-campaign> "${CMAKE_CURRENT_BINARY_DIR}/campaign_check" ${mpirun})
  set_tests_properties(programs:gouge_campaign PROPERTIES TIMEOUT 600 COST 90)
endif()
