# core: one folder per domain; every .cpp below src/core is part of the core library.
file(GLOB_RECURSE ASVSIM_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp")
add_library(asvsim_core STATIC ${ASVSIM_CORE_SOURCES})
add_library(asvsim::core ALIAS asvsim_core)
target_include_directories(asvsim_core PUBLIC "${PROJECT_SOURCE_DIR}/include"
                                       PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/core")
target_include_directories(asvsim_core SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(asvsim_core PUBLIC Eigen3::Eigen
                                  PRIVATE ${GeographicLib_LIBRARIES} yaml-cpp nlohmann_json::nlohmann_json PNG::PNG asvsim_warnings)
# only data_dir.cpp knows the source tree (so the other objects do not depend on where it is)
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/core/core/data_dir.cpp" PROPERTIES
                            COMPILE_DEFINITIONS ASVSIM_SOURCE_DATA_DIR="${ASVSIM_SOURCE_DATA_DIR}")

# io: recorders and Qt-free protocol codecs; every .cpp below src/io except the
# Qt transports in src/io/service and the adapters' *_adapter.cpp (their own libraries below).
file(GLOB_RECURSE ASVSIM_IO_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp")
list(FILTER ASVSIM_IO_SOURCES EXCLUDE REGEX "/io/service/")
list(FILTER ASVSIM_IO_SOURCES EXCLUDE REGEX "/io/imagery/")
list(FILTER ASVSIM_IO_SOURCES EXCLUDE REGEX "_adapter\\.cpp$")
list(REMOVE_ITEM ASVSIM_IO_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/io/version.cpp")
add_library(asvsim_io STATIC ${ASVSIM_IO_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/io/version.cpp")
add_library(asvsim::io ALIAS asvsim_io)
target_include_directories(asvsim_io PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(asvsim_io PUBLIC asvsim_core PRIVATE nlohmann_json::nlohmann_json PNG::PNG asvsim_warnings)

# imagery: georeferenced rasters (GeoTIFF in any CRS, PNG/JPEG + world file) through GDAL,
# for the GUI's imagery layer; its own library so only what draws imagery links GDAL.
add_library(asvsim_imagery STATIC "${CMAKE_CURRENT_SOURCE_DIR}/io/imagery/imagery.cpp")
add_library(asvsim::imagery ALIAS asvsim_imagery)
target_include_directories(asvsim_imagery PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(asvsim_imagery PUBLIC asvsim_core PRIVATE GDAL::GDAL asvsim_warnings)

# service: the simulator as a service over Unix-domain and TCP sockets (Qt Network).
file(GLOB_RECURSE ASVSIM_SERVICE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/io/service/*.cpp")
add_library(asvsim_service STATIC ${ASVSIM_SERVICE_SOURCES})
add_library(asvsim::service ALIAS asvsim_service)
target_include_directories(asvsim_service PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(asvsim_service PUBLIC asvsim_io Qt6::Core Qt6::Network
                                     PRIVATE nlohmann_json::nlohmann_json Threads::Threads asvsim_warnings)

# adapters (issue 7): the Qt transports of src/io/nmea, src/io/can, src/io/ardupilot
# over their Qt-free codecs in asvsim_io; each registers itself with the service's
# adapter registry (a static object), so the library is an OBJECT library: every
# program that links it gets every adapter, none is dropped by the linker.
file(GLOB_RECURSE ASVSIM_ADAPTER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/io/*_adapter.cpp")
add_library(asvsim_adapters OBJECT ${ASVSIM_ADAPTER_SOURCES})
add_library(asvsim::adapters ALIAS asvsim_adapters)
target_include_directories(asvsim_adapters PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(asvsim_adapters PUBLIC asvsim_service Qt6::Core Qt6::Network Qt6::SerialBus
                                      PRIVATE yaml-cpp nlohmann_json::nlohmann_json asvsim_warnings)
