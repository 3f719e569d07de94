find_package(benchmark REQUIRED)
add_executable(mien_bench PoseBench.cpp)
target_link_libraries(mien_bench PRIVATE mien::testsupport benchmark::benchmark)
mien_set_warnings(mien_bench)
