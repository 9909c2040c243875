# The JSON-lines batch evaluation server: protocol, sessions, transports.
add_library(eros_server protocol.cpp server.cpp line_reader.cpp transport.cpp)
target_link_libraries(eros_server PUBLIC eros_pool)

if(EROS_FUZZ)
  # libFuzzer (clang only) on the request parser. Build with scripts/fuzz.sh.
  add_executable(fuzz_request_parser ${PROJECT_SOURCE_DIR}/tests/fuzz/request_parser_fuzz.cpp)
  target_link_libraries(fuzz_request_parser PRIVATE eros_server)
  target_compile_options(fuzz_request_parser PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_request_parser PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
