# bench_proxy (make bench): relay latency, CPU and RSS of the native drone-proxy.
add_executable(bench_proxy bench_proxy.cpp)
target_link_libraries(bench_proxy PRIVATE tandem_proxy_core util)
target_compile_definitions(bench_proxy PRIVATE TANDEM_PROXY_BIN="$<TARGET_FILE:drone-proxy>"
  TANDEM_FIXTURE="${PROJECT_SOURCE_DIR}/tests/fixtures/ardrone2-navdata-full.bin")
add_dependencies(bench_proxy drone-proxy)
tandem_hosted(bench_proxy)
tandem_add_bench(bench_proxy)
