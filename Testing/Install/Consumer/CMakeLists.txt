# A project outside the tree that uses an installed vtketf.
cmake_minimum_required(VERSION 3.16)
project(vtketf_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(vtketf 0.2 REQUIRED)
add_executable(vtketf-consumer consumer.cxx)
target_link_libraries(vtketf-consumer PRIVATE vtketf::ETFFiltersMixture vtketf::ETFFiltersHistogram vtketf::Core)
