add_library(eros_rnn elman.cpp)
target_include_directories(eros_rnn PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eros_rnn PUBLIC Eigen3::Eigen)
