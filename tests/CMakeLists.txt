add_executable(eros_tests
  engine/world_test.cpp
  robot_model/robot_model_test.cpp
  robot_model/joint_map_test.cpp
  robot_model/robot_test.cpp
  robot_model/cpg/runge_kutta_gill_test.cpp
  robot_model/cpg/matsuoka_network_test.cpp
  robot_model/cpg/sensor_feedback_test.cpp
  rnn/elman_test.cpp
  ga/ssga_test.cpp
  evaluator/episode/problem_test.cpp
  evaluator/episode/fitness_test.cpp
  evaluator/episode/stand_test.cpp
  evaluator/episode/episode_test.cpp
  evaluator/episode/stability_learning_test.cpp
  evaluator/episode/disturbance_test.cpp
  evaluator/episode/settings_json_test.cpp
  evaluator/pool/pool_test.cpp
  evaluator/evolution/evolution_test.cpp
  evaluator/server/protocol_test.cpp
  evaluator/server/server_test.cpp
  evaluator/bench/benchmark_test.cpp
  cli/cli_test.cpp)
target_include_directories(eros_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(eros_tests PRIVATE eros_episode eros_pool eros_evolution eros_server eros_bench Catch2::Catch2WithMain
                                         nlohmann_json::nlohmann_json)
target_compile_definitions(eros_tests PRIVATE
  EROS_BINARY="$<TARGET_FILE:eros>"
  EROS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(eros_tests eros)
include(Catch)
catch_discover_tests(eros_tests)

# End to end through the scripts users run (Debian's Python, which has matplotlib).
find_program(EROS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(EROS_PYTHON)
  foreach(transport pipe tcp)
    add_test(NAME random_search_client_${transport}
             COMMAND ${EROS_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/examples/random_search_client.py
                     --eros $<TARGET_FILE:eros> --transport ${transport} --iterations 2 --batch 3 --seconds 1 --threads 2)
    set_tests_properties(random_search_client_${transport} PROPERTIES
                         PASS_REGULAR_EXPRESSION "\"transport\": \"${transport}\".*\"evaluations\": 6, \"server_exit\": 0")
  endforeach()
  add_test(NAME sweep_small
           COMMAND ${CMAKE_COMMAND} -E env ${EROS_PYTHON} ${PROJECT_SOURCE_DIR}/tests/scripts/sweep_check.py
                   $<TARGET_FILE:eros> ${PROJECT_SOURCE_DIR}/scripts/examples/sweep_small.json)
endif()
