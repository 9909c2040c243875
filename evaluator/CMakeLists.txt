add_library(eros_evaluator stand.cpp stability_learning.cpp disturbance.cpp benchmark.cpp episode.cpp fitness.cpp settings_json.cpp pool.cpp events.cpp evolution.cpp
  server_protocol.cpp server.cpp line_reader.cpp server_transport.cpp server_throughput.cpp)
target_include_directories(eros_evaluator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eros_evaluator PUBLIC eros_robot_model eros_ga eros_rnn Threads::Threads nlohmann_json::nlohmann_json)

if(EROS_FUZZ)
  # libFuzzer (clang only): the request parser alone. Build with scripts/fuzz.sh.
  add_executable(fuzz_request_parser ${PROJECT_SOURCE_DIR}/tests/fuzz/request_parser_fuzz.cpp server_protocol.cpp)
  target_include_directories(fuzz_request_parser PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_request_parser PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(fuzz_request_parser PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_request_parser PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
