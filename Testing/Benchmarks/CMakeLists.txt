# Benchmarks: built with the project, never run by ctest (see run.py / `make bench`).
add_executable(PreIntegrationTableBenchmark PreIntegrationTableBenchmark.cxx)
target_link_libraries(PreIntegrationTableBenchmark PRIVATE PreIntegration::PreIntegration)
