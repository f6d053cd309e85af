# End-to-end tests of the `trajbench` command with the bundled plugins (label e2e).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(e2e_plugins constant_velocity poly_kalman lane_follow sim_sampler fault)
add_test(NAME e2e.eval_baselines
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/eval_baselines_test.py
                 --trajbench $<TARGET_FILE:trajbench> --lib-dir ${CMAKE_BINARY_DIR}/lib
                 --work ${CMAKE_CURRENT_BINARY_DIR}/eval_baselines)
set_tests_properties(e2e.eval_baselines PROPERTIES LABELS e2e TIMEOUT 900)
# The benchmark server and its clients on loopback: serve, admin, submit, leaderboard, status,
# remote-eval.
add_test(NAME e2e.server_cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/server_cli_test.py
                 --trajbench $<TARGET_FILE:trajbench> --lib-dir ${CMAKE_BINARY_DIR}/lib
                 --work ${CMAKE_CURRENT_BINARY_DIR}/server_cli)
set_tests_properties(e2e.server_cli PROPERTIES LABELS e2e TIMEOUT 1800)
