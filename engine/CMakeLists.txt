add_library(eros_engine world.cpp terrain.cpp articulation.cpp joint_space_solver.cpp sphere_ground.cpp)
target_include_directories(eros_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eros_engine PUBLIC PkgConfig::BULLET)
