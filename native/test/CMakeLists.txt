# C unit tests of the native core, run by ctest (and by the Maven build in its test phase, once
# plainly and once under AddressSanitizer + UBSan).

function(teddyx_c_test name)
  add_executable(${name} ${name}.c)
  target_compile_options(${name} PRIVATE ${TEDDYX_WARNINGS} ${TEDDYX_SAN_FLAGS})
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_options(${name} PRIVATE ${TEDDYX_SAN_FLAGS})
  target_link_libraries(${name} PRIVATE teddyx_core)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

teddyx_c_test(test_version)
teddyx_c_test(test_handle_map)
teddyx_c_test(test_servo_timer)
teddyx_c_test(test_simulated_device)
teddyx_c_test(test_hdal_core)

if(TEDDYX_JNI)
  # The shared library must export JNI entry points and nothing else.
  add_test(NAME exports_only_jni_symbols
    COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:falconjni> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
endif()
