# The hardware link: the wire protocol (encode/decode of SensorData and
# JointCommand, CRC-32) and its UDP transport. The runner's hardware backend
# and the bridge emulator are built on it (see README.md here).
add_library(pab_hardware crc32.cpp wire_format.cpp udp_link.cpp)
add_library(pab::hardware ALIAS pab_hardware)
target_include_directories(pab_hardware PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(pab_hardware PUBLIC pab::common)
pab_target_defaults(pab_hardware)
