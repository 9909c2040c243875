# The evaluation pool on MPI: rank 0 drives, the other ranks evaluate. eros_mpi_pool holds
# the logic and does not link MPI; the module eros_mpi (liberos_mpi.so) is the only code
# that does, loaded at run time for --backend mpi.
add_library(eros_mpi_pool wire.cpp poll_pace.cpp remote_workers.cpp worker.cpp mpi_module.cpp)
target_link_libraries(eros_mpi_pool PUBLIC eros_pool PRIVATE ${CMAKE_DL_LIBS})

find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(eros_mpi MODULE mpi_transport.cpp)
  target_include_directories(eros_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(eros_mpi PRIVATE MPI::MPI_CXX)
  set_target_properties(eros_mpi PROPERTIES OUTPUT_NAME eros_mpi LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/eros)
  install(TARGETS eros_mpi LIBRARY DESTINATION lib/eros)
  set(EROS_HAVE_MPI ON CACHE INTERNAL "the MPI module is built")
else()
  message(STATUS "MPI not found: eros is built without --backend mpi (install libopenmpi-dev for it)")
  set(EROS_HAVE_MPI OFF CACHE INTERNAL "the MPI module is built")
endif()
