# The EROS body: URDF loader, the robot in a world with servos and sensors, postures, Table 1's joint map.
add_library(eros_robot_model robot_model.cpp joint_map.cpp robot.cpp joint_servo.cpp posture.cpp)
target_include_directories(eros_robot_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eros_robot_model PUBLIC eros_engine Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML)
target_compile_definitions(eros_robot_model PRIVATE EROS_DEFAULT_URDF="${CMAKE_CURRENT_SOURCE_DIR}/eros.urdf")

add_subdirectory(cpg)
