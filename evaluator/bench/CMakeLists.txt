# The benchmarks behind `eros bench`.
add_library(eros_bench stat.cpp benchmark.cpp server_throughput.cpp)
target_link_libraries(eros_bench PUBLIC eros_pool eros_server)
