# ROS 2 message types for the ROS 2 adapter (src/adapters/ros2): the IDL of idl/ros2/,
# one file per ROS package, turned into Fast DDS C++ types by fastddsgen at build time
# (into the build tree, never the source tree). Defines the static library
# asvsim_ros2_types (alias asvsim::ros2_types); its headers are included as
# "<package>.h" and "<package>PubSubTypes.h".

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(ASVSIM_FASTDDSGEN fastddsgen REQUIRED DOC "Fast DDS IDL code generator (Debian package fastddsgen)")

set(ASVSIM_ROS2_IDL_DIR "${PROJECT_SOURCE_DIR}/idl/ros2")
set(ASVSIM_ROS2_IDL_PACKAGES builtin_interfaces std_msgs geometry_msgs sensor_msgs nav_msgs rosgraph_msgs tf2_msgs)
set(ASVSIM_ROS2_GEN_DIR "${CMAKE_CURRENT_BINARY_DIR}/ros2_types")
file(MAKE_DIRECTORY "${ASVSIM_ROS2_GEN_DIR}")

file(GLOB ASVSIM_ROS2_IDL_FILES CONFIGURE_DEPENDS "${ASVSIM_ROS2_IDL_DIR}/*.idl")
set(ASVSIM_ROS2_GEN_SOURCES "")
set(ASVSIM_ROS2_IDL_INPUTS "")
foreach(pkg IN LISTS ASVSIM_ROS2_IDL_PACKAGES)
  list(APPEND ASVSIM_ROS2_GEN_SOURCES "${ASVSIM_ROS2_GEN_DIR}/${pkg}.h" "${ASVSIM_ROS2_GEN_DIR}/${pkg}.cxx"
              "${ASVSIM_ROS2_GEN_DIR}/${pkg}PubSubTypes.h" "${ASVSIM_ROS2_GEN_DIR}/${pkg}PubSubTypes.cxx")
  list(APPEND ASVSIM_ROS2_IDL_INPUTS "${ASVSIM_ROS2_IDL_DIR}/${pkg}.idl")
endforeach()
# One fastddsgen for every package, with a temporary directory of its own:
# fastddsgen preprocesses each IDL to <tmp>/<name>.idl.cc (the system's /tmp
# by default, shared by every build on the machine) and writes the code of
# each file an IDL includes again, so two fastddsgen at once (a parallel
# build, another build tree) overwrote each other's files and left a package
# without its PubSubTypes.cxx.
set(ASVSIM_ROS2_GEN_TMP "${ASVSIM_ROS2_GEN_DIR}/tmp")
add_custom_command(OUTPUT ${ASVSIM_ROS2_GEN_SOURCES}
                   COMMAND "${CMAKE_COMMAND}" -E make_directory "${ASVSIM_ROS2_GEN_TMP}"
                   COMMAND "${ASVSIM_FASTDDSGEN}" -replace -d "${ASVSIM_ROS2_GEN_DIR}" -t "${ASVSIM_ROS2_GEN_TMP}"
                           -I "${ASVSIM_ROS2_IDL_DIR}" ${ASVSIM_ROS2_IDL_INPUTS} > "${ASVSIM_ROS2_GEN_DIR}/fastddsgen.log"
                   DEPENDS ${ASVSIM_ROS2_IDL_FILES}
                   COMMENT "fastddsgen idl/ros2"
                   VERBATIM)

add_library(asvsim_ros2_types STATIC ${ASVSIM_ROS2_GEN_SOURCES})
add_library(asvsim::ros2_types ALIAS asvsim_ros2_types)
# generated code: not held to asvsim's warning flags; SYSTEM so its headers do not warn in ours
target_include_directories(asvsim_ros2_types SYSTEM PUBLIC "${ASVSIM_ROS2_GEN_DIR}")
target_link_libraries(asvsim_ros2_types PUBLIC fastrtps fastcdr)
