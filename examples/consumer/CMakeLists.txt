# A program built on an installed salto: it finds the package, links salto::salto and is
# compiled with this project's own flags (README.md).
cmake_minimum_required(VERSION 3.21)
project(salto_consumer LANGUAGES CXX)

find_package(salto 0.1 CONFIG REQUIRED)

add_executable(salto_consumer main.cpp)
target_link_libraries(salto_consumer PRIVATE salto::salto)
