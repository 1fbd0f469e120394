# A minimal application using an installed PreIntegration:
#   cmake -S Examples/Cxx -B build-example -DCMAKE_PREFIX_PATH=/some/prefix
#   cmake --build build-example && build-example/PreIntegrationTableExample
cmake_minimum_required(VERSION 3.12...3.27)
# C as well: Debian's VTK depends on MPI, whose CMake package needs it.
project(PreIntegrationTableExample LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(PreIntegration REQUIRED)

add_executable(PreIntegrationTableExample PreIntegrationTableExample.cxx)
target_link_libraries(PreIntegrationTableExample PRIVATE PreIntegration::PreIntegration)
