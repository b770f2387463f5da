/* Preloaded into the GUI tests of a sanitizer build (LD_PRELOAD, see CMakeLists.txt).
 *
 * Mesa and Qt unload some of their libraries with dlclose() before the program exits; what
 * those libraries allocated is then reported by LeakSanitizer as "<unknown module>", which
 * clang 14's suppressions cannot match, and what their globals still point to looks leaked.
 * Keeping every library mapped until exit lets LeakSanitizer follow those pointers and name
 * each library, so the leak check stays on for rotlab's own code. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
