# Google Benchmark executables: built by default, run by hand (never by CI).
# Speed goals of the issues are measured here, never asserted in tests.
find_package(benchmark REQUIRED)

function(lblcheck_add_bench name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark lblcheck_warnings)
endfunction()

# One line per benchmark executable:
