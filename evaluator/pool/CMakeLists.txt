# The evaluation pool: episodes on worker threads.
add_library(eros_pool pool.cpp)
target_link_libraries(eros_pool PUBLIC eros_episode Threads::Threads)
