add_executable(asvsim asvsim/main.cpp asvsim/serve.cpp)
target_link_libraries(asvsim PRIVATE asvsim::core asvsim::io asvsim::service asvsim::adapters CLI11::CLI11 asvsim_warnings)
