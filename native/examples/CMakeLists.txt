# The first examples of docs/jni.md: the C twin of org.teddyx.falcon.examples.VirtualWall, on the
# HDAL core and the simulated Falcon. ctest runs it for a counted number of servo ticks and checks
# where the tool settled: where the wall's spring balances the push, HAND / STIFFNESS = 2 mm in.

add_executable(virtual_wall virtual_wall.c)
target_compile_options(virtual_wall PRIVATE ${TEDDYX_WARNINGS} ${TEDDYX_SAN_FLAGS})
target_compile_definitions(virtual_wall PRIVATE _POSIX_C_SOURCE=200809L)
target_link_options(virtual_wall PRIVATE ${TEDDYX_SAN_FLAGS})
target_link_libraries(virtual_wall PRIVATE teddyx_core)

add_test(NAME example_virtual_wall COMMAND virtual_wall 2000)
set_tests_properties(example_virtual_wall PROPERTIES
  PASS_REGULAR_EXPRESSION "after 2000 ticks: (1\\.9|2\\.0|2\\.1) mm into the wall, which pushes back (0\\.9[5-9]|1\\.0[0-5]) N")
