# C unit tests of the native core, run by ctest (and by the Maven build in its test phase).

add_executable(test_version test_version.c)
target_compile_options(test_version PRIVATE ${TEDDYX_WARNINGS} ${TEDDYX_SAN_FLAGS})
target_link_options(test_version PRIVATE ${TEDDYX_SAN_FLAGS})
target_link_libraries(test_version PRIVATE teddyx_core)
add_test(NAME version_describes_linked_libraries COMMAND test_version)

# The shared library must export JNI entry points and nothing else.
add_test(NAME exports_only_jni_symbols
  COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:falconjni> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
