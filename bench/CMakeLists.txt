# Google Benchmark executables: built by default, run by hand (never by CI).
# Speed goals of the issues are measured here, never asserted in tests.
find_package(benchmark REQUIRED)

function(lblcheck_add_bench name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark lblcheck_warnings)
endfunction()

# One line per benchmark executable:
lblcheck_add_bench(bench_multilateration bench_multilateration.cpp lblcheck_oracle)
lblcheck_add_bench(bench_sweep bench_sweep.cpp lblcheck_sweep lblcheck_transport)
lblcheck_add_bench(bench_image_method bench_image_method.cpp lblcheck_acoustics)
lblcheck_add_bench(bench_inprocess bench_inprocess.cpp lblcheck_transport lblcheck_estimators)
lblcheck_add_bench(bench_transports bench_transports.cpp lblcheck_transport)
# What a crash costs (a planted plugin that crashes in create()), when the tests are built.
if(TARGET lblcheck_test_plugins)
  target_link_libraries(bench_transports PRIVATE lblcheck_test_plugins)
  target_compile_definitions(bench_transports PRIVATE LBLCHECK_BENCH_TEST_PLUGINS=1)
endif()
lblcheck_add_bench(bench_grt bench_grt.cpp lblcheck_replies)
lblcheck_add_bench(bench_table bench_table.cpp lblcheck_replies)
lblcheck_add_bench(bench_properties bench_properties.cpp lblcheck_fuzz lblcheck_transport)
lblcheck_add_bench(bench_mission bench_mission.cpp lblcheck_sim lblcheck_transport)
