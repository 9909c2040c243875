# The controller: Matsuoka CPG (Runge–Kutta–Gill), its analysis, the walking controller, Table 1 / Eq. 11.
add_library(eros_cpg matsuoka_network.cpp walking_controller.cpp balance_feedback.cpp cpg_analysis.cpp sensor_feedback.cpp)
target_link_libraries(eros_cpg PUBLIC eros_robot_model Eigen3::Eigen)
