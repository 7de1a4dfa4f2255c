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

# ---- Novint Falcon driver ----
# The emulated Falcon: a device model, and a umockdev ioctl handler playing usbdevfs in front of it.
add_library(falcon_model STATIC falcon_emulator/falcon_model.c)
target_include_directories(falcon_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(falcon_model PRIVATE ${TEDDYX_WARNINGS} ${TEDDYX_SAN_FLAGS})
target_compile_definitions(falcon_model PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(falcon_model PUBLIC teddyx_core)

foreach(t test_falcon_packet test_falcon_kinematics test_falcon_firmware test_spacemouse)
  teddyx_c_test(${t})
  target_link_libraries(${t} PRIVATE falcon_model)
endforeach()

# The driver against the Falcon emulated on umockdev, under its LD_PRELOAD. Not in the sanitizer
# build: AddressSanitizer must be the first library loaded, and the preload library would be.
pkg_check_modules(UMOCKDEV IMPORTED_TARGET umockdev-1.0)
find_program(UMOCKDEV_WRAPPER umockdev-wrapper)
if(UMOCKDEV_FOUND AND UMOCKDEV_WRAPPER AND NOT TEDDYX_SANITIZE)
  add_library(falcon_emulator STATIC falcon_emulator/falcon_usbfs.c)
  target_compile_options(falcon_emulator PRIVATE ${TEDDYX_WARNINGS})
  target_compile_definitions(falcon_emulator PRIVATE _GNU_SOURCE)
  target_link_libraries(falcon_emulator PUBLIC falcon_model PkgConfig::UMOCKDEV)

  add_executable(test_falcon_emulated test_falcon_emulated.c)
  target_compile_options(test_falcon_emulated PRIVATE ${TEDDYX_WARNINGS})
  target_compile_definitions(test_falcon_emulated PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(test_falcon_emulated PRIVATE falcon_emulator teddyx_core)
  add_test(NAME test_falcon_emulated COMMAND ${UMOCKDEV_WRAPPER} $<TARGET_FILE:test_falcon_emulated>)
  # Each of its awaits may take up to 60 s on a loaded machine (closing the device goes through the
  # emulator's ioctl handler thread, which load can starve for tens of seconds), so the whole test
  # gets room for several of them rather than a bound tighter than its own parts.
  set_tests_properties(test_falcon_emulated PROPERTIES TIMEOUT 600)

  # Runs a program (the JVM of the end-to-end test) against the emulated Falcon.
  add_executable(falcon-emulator-run falcon_emulator/falcon_emulator_run.c)
  target_compile_options(falcon-emulator-run PRIVATE ${TEDDYX_WARNINGS})
  target_compile_definitions(falcon-emulator-run PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(falcon-emulator-run PRIVATE falcon_emulator)
elseif(NOT TEDDYX_SANITIZE)
  message(WARNING "umockdev-1.0 or umockdev-wrapper not found: the emulated-Falcon tests are not built "
                  "(apt-get install umockdev libumockdev-dev)")
endif()
# ---- end of the Novint Falcon driver ----

if(TEDDYX_JNI)
  # The shared library must export JNI entry points and nothing else.
  add_test(NAME exports_only_jni_symbols
    COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:falconjni> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
endif()
