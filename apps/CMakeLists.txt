# asvsim: run, batch, merge; `asvsim serve` execs asvsim-serve, so that the
# headless runs start without Qt, the adapters and DDS (docs/architecture.md, Programs)
add_executable(asvsim asvsim/main.cpp asvsim/batch.cpp asvsim/companion.cpp)
target_link_libraries(asvsim PRIVATE asvsim::core asvsim::io CLI11::CLI11 asvsim_warnings)

add_executable(asvsim-serve asvsim/serve_main.cpp asvsim/serve.cpp asvsim/companion.cpp)
target_link_libraries(asvsim-serve PRIVATE asvsim::core asvsim::io asvsim::service asvsim::adapters CLI11::CLI11
                                           asvsim_warnings)
if(ASVSIM_BUILD_ROS2)
  target_link_libraries(asvsim-serve PRIVATE asvsim::adapter_ros2)
  target_compile_definitions(asvsim-serve PRIVATE ASVSIM_HAVE_ROS2=1)
endif()
# not a dependency of asvsim: tools/run-default.sh builds asvsim alone (no Qt); the
# tests that start `asvsim serve` depend on asvsim-serve themselves

# the reference navigation as its own process, a client of `asvsim serve`
add_executable(asvsim-nav asvsim-nav/main.cpp)
target_link_libraries(asvsim-nav PRIVATE asvsim::core asvsim::io CLI11::CLI11 asvsim_warnings)

if(ASVSIM_BUILD_GUI)
  add_subdirectory(asvsim-gui)
endif()
