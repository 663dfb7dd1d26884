lblcheck_add_test(NAME test_core SOURCES test_atomic_file.cpp test_error_stats.cpp test_parse_values.cpp
    test_seawater_sound_speed.cpp test_vehicle_motion.cpp test_clock_model.cpp test_bathymetry.cpp LIBS lblcheck_core)
