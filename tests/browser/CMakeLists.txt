# Browser tests (label browser): the real `rotlab serve` and its pages in headless Chromium,
# driven by Selenium (Debian's chromium, chromium-driver and python3-selenium, with Debian's
# python3 for its SciPy). Without them the test says what is missing and is skipped (exit 77).
find_program(ROTLAB_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ROTLAB_SYSTEM_PYTHON)
  find_program(ROTLAB_SYSTEM_PYTHON NAMES python3 REQUIRED)
endif()
add_test(NAME browser.serve_pages
         COMMAND ${ROTLAB_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/serve_pages_test.py
                 $<TARGET_FILE:rotlab> ${PROJECT_SOURCE_DIR}/examples/exercises/lecture.json)
set_tests_properties(browser.serve_pages PROPERTIES LABELS browser TIMEOUT 180 SKIP_RETURN_CODE 77
                     ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

# The vendored npm files still have their pinned sha256 and a licence (offline).
add_test(NAME browser.vendor_pins COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/vendor-web.sh --check)
set_tests_properties(browser.vendor_pins PROPERTIES LABELS browser TIMEOUT 30)
