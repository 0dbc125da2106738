# A user's project: finds the installed snarc package and links snarc::core.
cmake_minimum_required(VERSION 3.25)
project(snarc_consumer CXX)
find_package(snarc REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE snarc::core)
