# Sanitizer builds (ROTLAB_SANITIZE): what the GUI tests need to run with the leak check on.
# The shim is preloaded into Xvfb and the shell too, so it is built without the sanitizers.
add_library(rotlab_keep_loaded_modules SHARED keep_loaded_modules.c)
target_compile_options(rotlab_keep_loaded_modules PRIVATE -fno-sanitize=all)
target_link_options(rotlab_keep_loaded_modules PRIVATE -fno-sanitize=all)

# Gives every test of the calling directory the shim and the suppressions (call it after the
# directory's add_test calls; a test property can only be set where the test was added). A
# LD_PRELOAD or LSAN_OPTIONS of the caller's own is kept. ASAN_OPTIONS gets
# strict_string_checks=0 appended (a later flag wins): libxkbcommon-x11 strndup()s a buffer
# without a NUL, which is fine for strndup; the library and CLI tests keep the strict checks.
function(rotlab_sanitizer_gui_environment)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT_MODIFICATION
      "LD_PRELOAD=path_list_prepend:$<TARGET_FILE:rotlab_keep_loaded_modules>"
      "LSAN_OPTIONS=string_append::suppressions=${CMAKE_CURRENT_FUNCTION_LIST_DIR}/lsan.supp:print_suppressions=0"
      "ASAN_OPTIONS=string_append::strict_string_checks=0")
  endforeach()
endfunction()
