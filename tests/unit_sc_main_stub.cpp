// Unit-test binaries run GoogleTest's main(). Some link libraries that pull in
// libsystemc, whose main() they never use but whose reference to sc_main must
// still resolve (the sanitizer build keeps libsystemc.so on the link line, so
// the linker checks it). Reaching this would mean a unit test elaborated a
// simulation, which belongs in a gfx_systemc_test.
#include <cstdio>

extern "C" int sc_main(int, char*[]) {
  std::fputs("unit test binary: sc_main called; use gfx_systemc_test\n", stderr);
  return 1;
}
