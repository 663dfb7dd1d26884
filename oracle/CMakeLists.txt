# The benchmark multilateration solver: Ceres nonlinear least squares from
# several starts, the global least-squares minimum and its cost anywhere,
# geometry diagnostics (DOP, mirror roots, classification) and covariance.
# Ceres appears only in internal/ headers, so it is linked privately.
add_library(lblcheck_oracle STATIC
    multilateration.cpp
    multilateration_motion.cpp
    multilateration_options.cpp
    multilateration_input.cpp
    multilateration_linear.cpp
    multilateration_ceres.cpp
    multilateration_dop.cpp
    multilateration_classify.cpp
    multilateration_mirror.cpp
    multilateration_cost.cpp
    multilateration_global.cpp
    multilateration_newton.cpp)
target_link_libraries(lblcheck_oracle PUBLIC lblcheck_core PRIVATE Ceres::ceres lblcheck_warnings)
# The oracle never reads errno: without it square roots are inlined and the
# global search's cost grid vectorises (results are the same, sqrt being
# correctly rounded either way).
target_compile_options(lblcheck_oracle PRIVATE -fno-math-errno)
