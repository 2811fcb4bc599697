# Operations (deploy/, scripts/nightly-retrain): the real gda with Debian's
# systemd-analyze, nginx, openssl, Slurm and munge. A test whose package is
# missing prints why and is skipped (exit 77), never passed.
add_test(NAME deploy.nightly_retrain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nightly_retrain_test.sh $<TARGET_FILE:gda>)
set_tests_properties(deploy.nightly_retrain PROPERTIES LABELS db TIMEOUT 240)
add_test(NAME deploy.systemd_units COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/systemd_units_test.sh $<TARGET_FILE:gda>)
set_tests_properties(deploy.systemd_units PROPERTIES LABELS db TIMEOUT 60 SKIP_RETURN_CODE 77)
find_program(GDA_NODE_DEPLOY node)
if(GDA_NODE_DEPLOY AND EXISTS ${PROJECT_SOURCE_DIR}/node_modules/ws)
  add_test(NAME deploy.nginx_wss COMMAND ${GDA_NODE_DEPLOY} ${CMAKE_CURRENT_SOURCE_DIR}/nginx_e2e_test.mjs $<TARGET_FILE:gda>)
  set_tests_properties(deploy.nginx_wss PROPERTIES LABELS e2e TIMEOUT 60 SKIP_RETURN_CODE 77)
endif()
add_test(NAME deploy.slurm_retrain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_retrain_test.sh $<TARGET_FILE:gda>)
set_tests_properties(deploy.slurm_retrain PROPERTIES LABELS e2e TIMEOUT 120 SKIP_RETURN_CODE 77)
