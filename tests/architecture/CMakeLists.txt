# The dependency direction of docs/ARCHITECTURE.md and the rooms' internal/
# headers, checked on every #include of the source tree.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME architecture_layering
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME architecture_layering_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py --self-test)
