add_library(eros_robot_model robot_model.cpp joint_map.cpp robot.cpp posture.cpp matsuoka_network.cpp walking_controller.cpp cpg_analysis.cpp sensor_feedback.cpp)
target_include_directories(eros_robot_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eros_robot_model PUBLIC eros_engine Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML)
target_compile_definitions(eros_robot_model PRIVATE EROS_DEFAULT_URDF="${CMAKE_CURRENT_SOURCE_DIR}/eros.urdf")
