# SPDX-License-Identifier: MIT
# A program outside Dactyl's tree, built against an installed Dactyl:
#   cmake -S tests/install_consumer -B B -DCMAKE_PREFIX_PATH=<prefix>
# tests/install_test.cmake and tests/package_test.cmake build and run it.
cmake_minimum_required(VERSION 3.25)
project(DactylInstallConsumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Dactyl 0.1 REQUIRED COMPONENTS core gl)
message(STATUS "Dactyl ${Dactyl_VERSION} from ${Dactyl_DIR}, data in ${Dactyl_DATA_DIR}")

add_executable(spell_word main.cpp)
target_link_libraries(spell_word PRIVATE Dactyl::core Dactyl::gl)
target_compile_definitions(spell_word PRIVATE DACTYL_DATA_DIR="${Dactyl_DATA_DIR}")
