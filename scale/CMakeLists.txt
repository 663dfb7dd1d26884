# Sharded runs (sweeps and fuzz campaigns split over a cluster's tasks),
# their exactly-once merge, and the batch engines that run them (Slurm job
# arrays, GNU parallel).
add_library(lblcheck_scale STATIC
    batch_engine.cpp
    framed_file.cpp
    fuzz_shard.cpp
    resource_merge.cpp
    run_manifest.cpp
    shard_record.cpp
    shard_spec.cpp
    shard_sweep.cpp
    sweep_merge.cpp
    task_plan.cpp)
target_link_libraries(lblcheck_scale
    PUBLIC lblcheck_sweep lblcheck_fuzz nlohmann_json::nlohmann_json
    PRIVATE ZLIB::ZLIB lblcheck_warnings)
