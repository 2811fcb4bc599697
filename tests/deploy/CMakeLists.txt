# Operations (deploy/, scripts/nightly-retrain): the real gda with Debian's
# systemd-analyze, nginx, openssl, Slurm and munge. A test whose package is
# missing prints why and is skipped (exit 77), never passed.
add_test(NAME deploy.nightly_retrain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nightly_retrain_test.sh $<TARGET_FILE:gda>)
set_tests_properties(deploy.nightly_retrain PROPERTIES LABELS db TIMEOUT 120)
