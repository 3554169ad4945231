# A project outside the ompl_infeas tree, as a user writes one.
cmake_minimum_required(VERSION 3.24)
project(downstream LANGUAGES CXX)
find_package(ompl_infeas ${EXPECT_VERSION} REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE ompl_infeas::ompl_infeas)
