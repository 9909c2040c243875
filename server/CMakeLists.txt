# The request parser alone (nlohmann-json only), so the fuzz target can build it with clang.
add_library(eros_protocol protocol.cpp)
target_include_directories(eros_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eros_protocol PUBLIC nlohmann_json::nlohmann_json)

add_library(eros_server server.cpp line_reader.cpp transport.cpp throughput.cpp)
target_link_libraries(eros_server PUBLIC eros_protocol eros_evaluator Threads::Threads)

if(EROS_FUZZ)
  # libFuzzer: clang only. Build: cmake -DCMAKE_CXX_COMPILER=clang++ -DEROS_FUZZ=ON.
  add_executable(fuzz_request_parser fuzz_request_parser.cpp protocol.cpp)
  target_include_directories(fuzz_request_parser PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_request_parser PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(fuzz_request_parser PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_request_parser PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
