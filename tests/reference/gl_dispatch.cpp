#include "gl_dispatch.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstddef>
#include <fmt/format.h>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "client_memory.h"

namespace gfx::ref {
namespace {

using trace::Arg;
using trace::ArgKind;
using trace::Call;
using trace::CallId;

constexpr std::string_view kSignatures[] = {
#define GFX_CALL(name, sig) sig,
#include "calls.def"
#undef GFX_CALL
};

constexpr CallId kRendererCalls[] = {
    CallId::window,           CallId::present,           CallId::data,
    CallId::unmodelled,       CallId::glVertexPointer,   CallId::glNormalPointer,
    CallId::glColorPointer,   CallId::glTexCoordPointer, CallId::glInterleavedArrays,
    CallId::glDrawArrays,     CallId::glDrawElements,    CallId::glDrawRangeElements,
    CallId::glArrayElement,   CallId::glCallList,        CallId::glCallLists,
    CallId::glTexImage2D,     CallId::glEnableClientState, CallId::glDisableClientState,
    CallId::glEnable,         CallId::glDisable,           CallId::glNewList,
    CallId::glEndList,        CallId::glListBase,          CallId::glGenLists,
    CallId::glDeleteLists,
    // Client memory (data blocks) or output buffers: the renderer's own
    // handlers size and check them.
    CallId::glBitmap,         CallId::glDrawPixels,        CallId::glReadPixels,
    CallId::glPixelMapfv,     CallId::glPixelMapuiv,       CallId::glPixelMapusv,
    CallId::glPolygonStipple, CallId::glMap1f,             CallId::glMap1d,
    CallId::glMap2f,          CallId::glMap2d,             CallId::glSelectBuffer,
    CallId::glFeedbackBuffer, CallId::glSecondaryColorPointer, CallId::glFogCoordPointer,
    CallId::glEdgeFlagPointer, CallId::glMultiDrawArrays,  CallId::glBufferData,
    CallId::glBufferSubData,  CallId::glDeleteBuffers,     CallId::glDeleteQueries,
    CallId::glDeleteTextures, CallId::glPrioritizeTextures, CallId::glTexImage1D,
    CallId::glTexImage3D,     CallId::glTexSubImage1D,     CallId::glTexSubImage2D,
    CallId::glTexSubImage3D,  CallId::glCompressedTexImage1D, CallId::glCompressedTexImage2D,
    CallId::glCompressedTexImage3D, CallId::glCompressedTexSubImage1D, CallId::glCompressedTexSubImage2D,
    CallId::glCompressedTexSubImage3D,
};

constexpr bool is_renderer_call(CallId id) {
  for (CallId c : kRendererCalls)
    if (c == id) return true;
  return false;
}

// C types of GL: GLenum, GLbitfield and GLuint are all unsigned int, GLint
// and GLsizei int, GLboolean and GLubyte unsigned char; the check is on
// these, which is what the calling convention sees.
template <typename T>
constexpr bool letter_fits(char letter) {
  using U = std::remove_cv_t<std::remove_pointer_t<T>>;
  const std::string_view ok = std::is_same_v<U, GLfloat>    ? "fFM"
                              : std::is_same_v<U, GLdouble> ? "dN"
                              : std::is_same_v<U, GLuint>   ? "epkbu"
                              : std::is_same_v<U, GLint>    ? "iI"
                              : std::is_same_v<U, GLubyte>  ? "zC"
                              : std::is_same_v<U, GLbyte>   ? "c"
                              : std::is_same_v<U, GLshort>  ? "s"
                              : std::is_same_v<U, GLushort> ? "S"
                                                            : "";
  return ok.find(letter) != std::string_view::npos;
}

template <typename F>
struct GlFunction;
template <typename R, typename... P>
struct GlFunction<R (*)(P...)> {
  using Params = std::tuple<P...>;
  static constexpr size_t kParams = sizeof...(P);
  static constexpr size_t kPointers = (size_t{0} + ... + size_t{std::is_pointer_v<P>});
  static constexpr size_t kScalars = kParams - kPointers;
};

template <typename Fn>
using Pointee = std::remove_cv_t<std::remove_pointer_t<std::tuple_element_t<GlFunction<Fn>::kParams - 1,
                                                                            typename GlFunction<Fn>::Params>>>;

// Scalars first, then pointers (all to one non-void type) taking the
// remaining letters in equal shares.
template <typename Fn, size_t... I>
constexpr bool signature_matches(std::string_view sig, std::index_sequence<I...>) {
  using G = GlFunction<Fn>;
  using Params = typename G::Params;
  if (sig.size() < G::kScalars) return false;
  bool ok = ((I < G::kScalars ? !std::is_pointer_v<std::tuple_element_t<I, Params>> &&
                                    letter_fits<std::tuple_element_t<I, Params>>(sig[I])
                              : std::is_pointer_v<std::tuple_element_t<I, Params>>) && ... && true);
  if constexpr (G::kPointers == 0) {
    return ok && sig.size() == G::kScalars;
  } else {
    using E = Pointee<Fn>;
    if constexpr (std::is_void_v<E>) {
      return false;
    } else {
      ok = ok && (((I < G::kScalars) || std::is_same_v<std::remove_cv_t<std::remove_pointer_t<
                                                          std::tuple_element_t<I, Params>>>, E>) && ... && true);
      for (size_t k = G::kScalars; k < sig.size(); ++k) ok = ok && letter_fits<E>(sig[k]);
      return ok && sig.size() > G::kScalars;
    }
  }
}

// The value as the GL parameter type T takes it: the trace keeps the type
// the program passed, so this is a plain C conversion of the stored value.
template <typename T>
T convert(const Arg& a) {
  if constexpr (std::is_floating_point_v<T>) {
    switch (a.kind) {
      case ArgKind::Float: return static_cast<T>(a.f);
      case ArgKind::Double: return static_cast<T>(a.d);
      default: return static_cast<T>(a.as_double());
    }
  } else {
    switch (a.kind) {
      case ArgKind::Float: case ArgKind::Double: return static_cast<T>(a.as_int());
      case ArgKind::Byte: case ArgKind::Short: case ArgKind::Int: return static_cast<T>(a.i);
      default: return static_cast<T>(a.u);
    }
  }
}

constexpr size_t kListCapacity = 16;

template <auto Fn, size_t... I>
void invoke(const Call& c, std::index_sequence<I...>) {
  using G = GlFunction<decltype(Fn)>;
  using Params = typename G::Params;
  if (c.argc < G::kScalars)
    throw ReplayError(fmt::format("{}: {} arguments, expected at least {}", trace::call_info(c.id).name,
                                  c.argc, G::kScalars));
  if constexpr (G::kPointers == 0) {
    if (c.argc != G::kScalars)
      throw ReplayError(fmt::format("{}: {} arguments, expected {}", trace::call_info(c.id).name, c.argc,
                                    G::kScalars));
    Fn(convert<std::tuple_element_t<I, Params>>(c.args[I])...);
  } else {
    using E = Pointee<decltype(Fn)>;
    const size_t rest = c.argc - G::kScalars;
    if (rest == 0 || rest % G::kPointers != 0 || rest / G::kPointers > kListCapacity)
      throw ReplayError(fmt::format("{}: {} values do not fit its {} array argument(s)",
                                    trace::call_info(c.id).name, rest, G::kPointers));
    const size_t share = rest / G::kPointers;
    std::array<std::array<E, kListCapacity>, G::kPointers> lists{};
    for (size_t k = 0; k < rest; ++k) lists[k / share][k % share] = convert<E>(c.args[G::kScalars + k]);
    const auto param = [&]<size_t K>(std::integral_constant<size_t, K>) {
      using P = std::tuple_element_t<K, Params>;
      if constexpr (K < G::kScalars) return convert<P>(c.args[K]);
      else return static_cast<P>(lists[K - G::kScalars].data());
    };
    Fn(param(std::integral_constant<size_t, I>{})...);
  }
}

template <auto Fn>
void generic(const Call& c) {
  invoke<Fn>(c, std::make_index_sequence<GlFunction<decltype(Fn)>::kParams>{});
}

template <CallId Id, auto Fn>
constexpr GlHandler pick() {
  if constexpr (is_renderer_call(Id)) {
    return nullptr;
  } else {
    using G = GlFunction<decltype(Fn)>;
    static_assert(signature_matches<decltype(Fn)>(kSignatures[size_t(Id)], std::make_index_sequence<G::kParams>{}),
                  "calls.def signature does not match the GL prototype");
    return &generic<Fn>;
  }
}

// Trace-structure records are named like functions so that the table below
// can name every call; they are renderer calls and never called from here.
void window() {}
void present() {}
void data() {}
void unmodelled() {}

constexpr GlHandler kHandlers[] = {
#define GFX_CALL(name, sig) pick<CallId::name, &name>(),
#include "calls.def"
#undef GFX_CALL
};
static_assert(std::size(kHandlers) == trace::kCallCount);

}  // namespace

GlHandler generic_gl_handler(CallId id) {
  const auto k = static_cast<size_t>(id);
  return k < trace::kCallCount ? kHandlers[k] : nullptr;
}

bool needs_renderer(CallId id) { return is_renderer_call(id); }

}  // namespace gfx::ref
