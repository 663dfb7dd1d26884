# Reply-time tables: building, files, bilinear interpolation, interpolation
# error, and the table / interp-error / trigger-study CLIs.
lblcheck_add_test(NAME test_table
    SOURCES test_table_paper.cpp test_table_csv.cpp test_table_interp.cpp test_table_cli.cpp
    LIBS lblcheck_replies)
add_dependencies(test_table lblcheck)  # test_table_cli.cpp runs the binary
lblcheck_add_test(NAME test_trigger_study
    SOURCES test_trigger_study.cpp test_sloping_replies.cpp
    LIBS lblcheck_replies)
# compare-models (Figure 6) through the binary.
lblcheck_add_test(NAME test_compare_models_cli SOURCES test_compare_models_cli.cpp
                  LIBS lblcheck_core)
add_dependencies(test_compare_models_cli lblcheck)
# A moving vehicle's round trips: iterated back leg against the closed form.
lblcheck_add_test(NAME test_moving_replies SOURCES test_moving_replies.cpp test_one_way_replies.cpp
    LIBS lblcheck_replies)
# Bellhop's arrivals files in: the reader, the receiver grid and the arr:
# source against the image method; sweep, table and mission through the binary.
lblcheck_add_test(NAME test_bellhop_arrivals SOURCES test_bellhop_arrivals.cpp
                  LIBS lblcheck_replies)
lblcheck_add_test(NAME test_bellhop_arrivals_cli SOURCES test_bellhop_arrivals_cli.cpp
                  LIBS lblcheck_core)
add_dependencies(test_bellhop_arrivals_cli lblcheck)
