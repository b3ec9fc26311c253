# A program of its own that embeds intgrl: built against an installed copy
# (cmake --install build --prefix P), as any other project would use it.
#
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=P
#   cmake --build build-embed && build-embed/embed_gimbal     # from the project root
cmake_minimum_required(VERSION 3.25)
project(embed_gimbal LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(intgrl REQUIRED)

add_executable(embed_gimbal main.cpp)
target_link_libraries(embed_gimbal PRIVATE intgrl::intgrl)
