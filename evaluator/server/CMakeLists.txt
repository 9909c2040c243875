# The JSON-lines batch evaluation server: protocol, sessions, transports.
add_library(eros_server protocol.cpp server.cpp line_reader.cpp transport.cpp)
target_link_libraries(eros_server PUBLIC eros_pool)
