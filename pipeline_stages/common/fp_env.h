// Floating-point environment of a draw: Mesa's draw module and llvmpipe's
// rasterizer threads run with denormals flushed to zero (FTZ and DAZ set
// in MXCSR, draw_pt.c util_fpstate_set_denorms_to_zero); a draw here does
// too, so that hostile denormal inputs give the same results.
#pragma once

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace gfx {

class DenormalsAreZero {
 public:
#if defined(__SSE__) || defined(__x86_64__)
  DenormalsAreZero() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }
  ~DenormalsAreZero() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
#endif
  DenormalsAreZero(const DenormalsAreZero&) = delete;
  DenormalsAreZero& operator=(const DenormalsAreZero&) = delete;
};

}  // namespace gfx
