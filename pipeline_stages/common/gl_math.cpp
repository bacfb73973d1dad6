#include "gl_math.h"

namespace gfx {

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 p;
  for (int i = 0; i < 4; ++i) {
    const float ai0 = a.at(i, 0), ai1 = a.at(i, 1), ai2 = a.at(i, 2), ai3 = a.at(i, 3);
    for (int j = 0; j < 4; ++j)
      p.at(i, j) = ai0 * b.at(0, j) + ai1 * b.at(1, j) + ai2 * b.at(2, j) + ai3 * b.at(3, j);
  }
  return p;
}

Vec4 operator*(const Mat4& a, const Vec4& v) {
  Vec4 r;
  for (int i = 0; i < 4; ++i)
    r[i] = a.at(i, 0) * v.x + a.at(i, 1) * v.y + a.at(i, 2) * v.z + a.at(i, 3) * v.w;
  return r;
}

Mat4 transpose(const Mat4& a) {
  Mat4 t;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) t.at(i, j) = a.at(j, i);
  return t;
}

bool invert(const Mat4& a, Mat4& out) {
  // Cofactor expansion in double: the normal matrix of a well-conditioned
  // modelview then rounds once, to float.
  double inv[16], m[16];
  for (int i = 0; i < 16; ++i) m[i] = a.m[i];
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] +
           m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] -
           m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] +
           m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] -
            m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] -
           m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] +
           m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] -
           m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] +
            m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] +
           m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] -
           m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] +
            m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] -
            m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] -
           m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] +
           m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] -
            m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] +
            m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  const double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  out = Mat4{};
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return false;
  const double r = 1.0 / det;
  for (int i = 0; i < 16; ++i) out.m[i] = static_cast<float>(inv[i] * r);
  return true;
}

void mat_translate(Mat4& mat, float x, float y, float z) {
  auto& m = mat.m;
  m[12] = m[0] * x + m[4] * y + m[8] * z + m[12];
  m[13] = m[1] * x + m[5] * y + m[9] * z + m[13];
  m[14] = m[2] * x + m[6] * y + m[10] * z + m[14];
  m[15] = m[3] * x + m[7] * y + m[11] * z + m[15];
}

void mat_scale(Mat4& mat, float x, float y, float z) {
  auto& m = mat.m;
  for (int r = 0; r < 4; ++r) {
    m[r] *= x;
    m[4 + r] *= y;
    m[8 + r] *= z;
  }
}

void mat_rotate(Mat4& mat, float angle, float x, float y, float z) {
  // sin/cos in double then rounded, and the axis-aligned shortcuts, as Mesa.
  const float s = static_cast<float>(std::sin(angle * M_PI / 180.0));
  const float c = static_cast<float>(std::cos(angle * M_PI / 180.0));
  Mat4 r;
  const auto R = [&r](int row, int col) -> float& { return r.at(row, col); };
  bool optimized = false;
  if (x == 0.0f) {
    if (y == 0.0f) {
      if (z != 0.0f) {
        optimized = true;
        R(0, 0) = c;
        R(1, 1) = c;
        R(0, 1) = z < 0.0f ? s : -s;
        R(1, 0) = z < 0.0f ? -s : s;
      }
    } else if (z == 0.0f) {
      optimized = true;
      R(0, 0) = c;
      R(2, 2) = c;
      R(0, 2) = y < 0.0f ? -s : s;
      R(2, 0) = y < 0.0f ? s : -s;
    }
  } else if (y == 0.0f && z == 0.0f) {
    optimized = true;
    R(1, 1) = c;
    R(2, 2) = c;
    R(1, 2) = x < 0.0f ? s : -s;
    R(2, 1) = x < 0.0f ? -s : s;
  }
  if (!optimized) {
    const float mag = std::sqrt(x * x + y * y + z * z);
    if (!(mag > 1.0e-4f)) return;  // no rotation (also NaN axes)
    x /= mag;
    y /= mag;
    z /= mag;
    const float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s, one_c = 1.0f - c;
    R(0, 0) = (one_c * xx) + c;
    R(0, 1) = (one_c * xy) - zs;
    R(0, 2) = (one_c * zx) + ys;
    R(1, 0) = (one_c * xy) + zs;
    R(1, 1) = (one_c * yy) + c;
    R(1, 2) = (one_c * yz) - xs;
    R(2, 0) = (one_c * zx) - ys;
    R(2, 1) = (one_c * yz) + xs;
    R(2, 2) = (one_c * zz) + c;
  }
  mat = mat * r;
}

void mat_frustum(Mat4& mat, float l, float r, float b, float t, float n, float f) {
  Mat4 p;
  p.at(0, 0) = (2.0f * n) / (r - l);
  p.at(0, 2) = (r + l) / (r - l);
  p.at(1, 1) = (2.0f * n) / (t - b);
  p.at(1, 2) = (t + b) / (t - b);
  p.at(2, 2) = -(f + n) / (f - n);
  p.at(2, 3) = -(2.0f * f * n) / (f - n);
  p.at(3, 2) = -1.0f;
  p.at(3, 3) = 0.0f;
  mat = mat * p;
}

void mat_ortho(Mat4& mat, float l, float r, float b, float t, float n, float f) {
  Mat4 p;
  p.at(0, 0) = 2.0f / (r - l);
  p.at(0, 3) = -(r + l) / (r - l);
  p.at(1, 1) = 2.0f / (t - b);
  p.at(1, 3) = -(t + b) / (t - b);
  p.at(2, 2) = -2.0f / (f - n);
  p.at(2, 3) = -(f + n) / (f - n);
  mat = mat * p;
}

}  // namespace gfx
