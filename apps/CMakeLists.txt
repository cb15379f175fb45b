add_executable(asvsim asvsim/main.cpp)
target_link_libraries(asvsim PRIVATE asvsim::core asvsim::io CLI11::CLI11 asvsim_warnings)
