add_library(eros_evaluator stand.cpp benchmark.cpp episode.cpp fitness.cpp)
target_include_directories(eros_evaluator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eros_evaluator PUBLIC eros_robot_model Threads::Threads)
