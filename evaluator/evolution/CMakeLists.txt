# SSGA runs on the pool: events, checkpoints, resume.
add_library(eros_evolution evolution.cpp events.cpp trials.cpp)
target_link_libraries(eros_evolution PUBLIC eros_pool eros_ga PRIVATE eros_build_info)
