add_library(eros_evaluator stand.cpp stability_learning.cpp disturbance.cpp benchmark.cpp episode.cpp fitness.cpp settings_json.cpp pool.cpp events.cpp evolution.cpp)
target_include_directories(eros_evaluator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eros_evaluator PUBLIC eros_robot_model eros_ga eros_rnn Threads::Threads nlohmann_json::nlohmann_json)
