# Sanitizer builds (ROTLAB_SANITIZE): what the GUI tests need to run with the leak check on.
# The shim is preloaded into Xvfb and the shell too, so it is built without the sanitizers.
add_library(rotlab_keep_loaded_modules SHARED keep_loaded_modules.c)
target_compile_options(rotlab_keep_loaded_modules PRIVATE -fno-sanitize=all)
target_link_options(rotlab_keep_loaded_modules PRIVATE -fno-sanitize=all)

# Gives every test of the calling directory the shim and the suppressions (call it after the
# directory's add_test calls; a test property can only be set where the test was added). A
# LD_PRELOAD or LSAN_OPTIONS of the caller's own is kept. ASAN_OPTIONS gets two flags appended
# (a later flag wins), which the library and CLI tests do not need:
#   strict_string_checks=0: libxkbcommon-x11 strndup()s a buffer without a NUL, which is fine
#     for strndup;
#   intercept_tls_get_addr=0: with it, the leak check at exit now and then read a dynamic-TLS
#     range of the main thread that was garbage ("DTLS 15 at 0x1cd9-0x1800002ddb" with
#     LSAN_OPTIONS=verbosity=1:log_threads=1) and its tracer crashed ("Tracer caught signal
#     11"). Without it the leak check scans the threads' stacks and static TLS only; rotlab's
#     code keeps no heap pointer in thread-local storage.
function(rotlab_sanitizer_gui_environment)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT_MODIFICATION
      "LD_PRELOAD=path_list_prepend:$<TARGET_FILE:rotlab_keep_loaded_modules>"
      "LSAN_OPTIONS=string_append::suppressions=${CMAKE_CURRENT_FUNCTION_LIST_DIR}/lsan.supp:print_suppressions=0"
      "ASAN_OPTIONS=string_append::strict_string_checks=0:intercept_tls_get_addr=0")
  endforeach()
endfunction()
