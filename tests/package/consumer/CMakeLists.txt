# A project of a cmerl user: find_package(cmerl) against an installed cmerl, one MDP and one
# model (tests/package/consumer_test.sh builds it against a staged install).
cmake_minimum_required(VERSION 3.20)
project(cmerl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(cmerl 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE cmerl::cmerl)
