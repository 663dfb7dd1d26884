# Gaussian ray tracing: the tracer against closed forms, the fan's weights,
# GRT against the image method, the general 3-D path, compare-models.
lblcheck_add_test(NAME test_grt
    SOURCES test_ray_trace.cpp test_ray_fan.cpp test_grt_model.cpp test_grt_input.cpp
            test_compare_models_cli.cpp
    LIBS lblcheck_acoustics)
add_dependencies(test_grt lblcheck)  # test_compare_models_cli.cpp runs the binary
# Reply-time tables: building, files, bilinear interpolation, interpolation
# error, the trigger study, and the table / interp-error / trigger-study CLIs.
lblcheck_add_test(NAME test_table
    SOURCES test_table_paper.cpp test_table_csv.cpp test_table_interp.cpp test_table_cli.cpp
    LIBS lblcheck_acoustics)
add_dependencies(test_table lblcheck)  # test_table_cli.cpp runs the binary
lblcheck_add_test(NAME test_trigger_study
    SOURCES test_trigger_study.cpp
    LIBS lblcheck_acoustics)
