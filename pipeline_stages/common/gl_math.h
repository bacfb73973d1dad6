// Small fixed-size float vectors and 4x4 matrices with OpenGL's conventions.
//
// Fidelity note: matrices are column-major float, built and multiplied with
// the same formulas Mesa uses for glOrtho/glFrustum/glRotate/glTranslate/
// glScale (src/mesa/math/m_matrix.c), so the transforms round as Mesa's do.
// Vertex transforms use the premultiplied modelview-projection matrix, as
// Mesa's fixed-function vertex program does.
#pragma once

#include <array>
#include <cmath>

namespace gfx {

struct Vec3 {
  float x = 0, y = 0, z = 0;
};
struct Vec4 {
  float x = 0, y = 0, z = 0, w = 0;
  float& operator[](int i) { return (&x)[i]; }
  float operator[](int i) const { return (&x)[i]; }
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline float length(Vec3 a) { return std::sqrt(dot(a, a)); }
// Normalises like GPU NRM (x * rsqrt(dot)); a zero vector stays zero rather
// than becoming NaN, as Mesa's draw module does.
inline Vec3 normalize(Vec3 a) {
  const float d = dot(a, a);
  return d > 0.0f ? a * (1.0f / std::sqrt(d)) : a;
}

// Column-major: m[col*4 + row], as glLoadMatrixf takes it.
struct Mat4 {
  std::array<float, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

  static Mat4 identity() { return Mat4{}; }
  float& at(int row, int col) { return m[col * 4 + row]; }
  float at(int row, int col) const { return m[col * 4 + row]; }
  bool is_identity() const { return *this == Mat4{}; }
  bool operator==(const Mat4& o) const { return m == o.m; }
};

Mat4 operator*(const Mat4& a, const Mat4& b);
Vec4 operator*(const Mat4& a, const Vec4& v);
Mat4 transpose(const Mat4& a);
// General inverse; returns false (and leaves `out` identity) when singular.
bool invert(const Mat4& a, Mat4& out);

// In-place right-multiplications that glTranslate/glScale/glRotate/
// glFrustum/glOrtho perform on the current matrix.
void mat_translate(Mat4& m, float x, float y, float z);
void mat_scale(Mat4& m, float x, float y, float z);
void mat_rotate(Mat4& m, float angle_deg, float x, float y, float z);
void mat_frustum(Mat4& m, float l, float r, float b, float t, float n, float f);
void mat_ortho(Mat4& m, float l, float r, float b, float t, float n, float f);

}  // namespace gfx
