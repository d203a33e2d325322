add_executable(bench_ahat bench_ahat.cpp)
target_link_libraries(bench_ahat PRIVATE cstab::core benchmark::benchmark)
