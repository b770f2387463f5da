# Install tests (label install): the build installed into a fresh temporary prefix, and the
# Debian package built by CPack, each checked from the outside like a user would.
add_test(NAME install.prefix
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} $<IF:$<BOOL:${ROTLAB_BUILD_GUI}>,ON,OFF>)
set_tests_properties(install.prefix PROPERTIES LABELS install TIMEOUT 120)

# cpack -G DEB into a temporary folder, checked with dpkg-deb (about 10 s without the GUI,
# 20-30 s with it; dpkg-shlibdeps comes from dpkg-dev, desktop-file-validate from
# desktop-file-utils: scripts/install-deps.sh installs both).
find_program(ROTLAB_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(ROTLAB_DPKG_SHLIBDEPS)
  add_test(NAME install.package_deb
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_deb_test.sh ${CMAKE_CPACK_COMMAND} ${PROJECT_BINARY_DIR}
            ${PROJECT_VERSION} $<IF:$<BOOL:${ROTLAB_BUILD_GUI}>,ON,OFF> $<IF:$<TARGET_EXISTS:rotlab_serve>,ON,OFF>)
  set_tests_properties(install.package_deb PROPERTIES LABELS "install;package" TIMEOUT 300)
else()
  message(WARNING "dpkg-shlibdeps not found (package dpkg-dev): the .deb test install.package_deb is not defined")
endif()
