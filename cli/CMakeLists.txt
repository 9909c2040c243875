add_executable(eros main.cpp common.cpp model_command.cpp stand_command.cpp bench_command.cpp eval_command.cpp evolve_command.cpp serve_command.cpp)
target_include_directories(eros PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(eros PRIVATE eros_episode eros_pool eros_evolution eros_server eros_bench cxxopts::cxxopts nlohmann_json::nlohmann_json)
set_target_properties(eros PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# eros --version: the version and the git commit of the build, refreshed at every build.
add_custom_target(eros_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/eros_version.hpp
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/eros_version.hpp)
add_dependencies(eros eros_version_header)
target_include_directories(eros PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
