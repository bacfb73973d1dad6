#include "trace_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "trace_io.h"

namespace gfx::trace::test {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "gfxsim-trace-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_file(const std::string& path, const std::string& bytes) {
  // A new file each time: ext4 flushes a file truncated and rewritten in
  // place to disk, which makes thousands of rewrites slow.
  std::error_code ec;
  std::filesystem::remove(path, ec);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw std::runtime_error("cannot write " + path);
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<Call> read_all(const std::string& path) {
  auto reader = open_trace(path);
  std::vector<Call> calls;
  Call c;
  while (reader->next(c)) calls.push_back(c);
  return calls;
}

std::string to_text(const std::vector<Call>& calls) {
  std::ostringstream s;
  auto w = make_text_writer(s);
  for (const auto& c : calls) w->write(c);
  w->finish();
  return s.str();
}

std::string to_binary(const std::vector<Call>& calls) {
  std::ostringstream s;
  auto w = make_binary_writer(s);
  for (const auto& c : calls) w->write(c);
  w->finish();
  return s.str();
}

std::string read_error(const std::string& path) {
  try {
    auto reader = open_trace(path);
    Call c;
    while (reader->next(c)) {
    }
  } catch (const TraceError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << ": expected a TraceError, the trace read cleanly";
  return "";
}

namespace {

constexpr uint32_t kFloatBits[] = {
    0x00000000, 0x80000000, 0x3F800000, 0xBF800000, 0x3DCCCCCD, 0x7F800000, 0xFF800000,
    0x7FC00000, 0xFFC00000, 0x7FA00001, 0xFFFFFFFF, 0x7FC00001, 0x00000001, 0x80000001,
    0x007FFFFF, 0x00800000, 0x7F7FFFFF, 0xFF7FFFFF, 0x4B800001, 0x33D6BF95, 0x40490FDB};
constexpr uint64_t kDoubleBits[] = {
    0x0000000000000000, 0x8000000000000000, 0x3FF0000000000000, 0x3FB999999999999A,
    0x7FF0000000000000, 0xFFF0000000000000, 0x7FF8000000000000, 0xFFF8000000000000,
    0x7FF0000000000001, 0xFFFFFFFFFFFFFFFF, 0x7FF8000000000001, 0x0000000000000001,
    0x8000000000000001, 0x000FFFFFFFFFFFFF, 0x0010000000000000, 0x7FEFFFFFFFFFFFFF,
    0xFFEFFFFFFFFFFFFF, 0x3FB99999A0000000, 0x400921FB54442D18};
constexpr int64_t kInts[] = {std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max(),
                             0, -1, 1, 12345};
constexpr uint64_t kUInts[] = {0, 1, 0xFFFFFFFF, 0x80000000};
constexpr int64_t kBytes[] = {-128, 127, 0, -1};
constexpr uint64_t kUBytes[] = {0, 255, 128};
constexpr int64_t kShorts[] = {-32768, 32767, 0, -1};
constexpr uint64_t kUShorts[] = {0, 65535, 1};
constexpr uint64_t kBools[] = {0, 1, 2, 255};
constexpr uint64_t kBits[] = {0, 0x4100, 0xFFFFFFFF, 0x10000000, 0x80004000, 0x1};
constexpr uint64_t kEnums[] = {0x0B50, 0x4000, 0x1401, 0xFFFFFFFF, 0x12345, 0x0, 0x1};
constexpr uint64_t kModes[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 0x1234};
constexpr uint64_t kFactors[] = {0, 1, 0x302, 0x303, 0xFFFF};
constexpr DataRef kRefs[] = {{0, 0}, {1, 0}, {0xFFFFFFFF, 0xFFFFFFFF}, {7, 12}};

constexpr uint32_t kEnumValues[] = {
#define GFX_ENUM(name, value) value,
#include "gl_enums.def"
#undef GFX_ENUM
};

template <typename T, size_t N>
const T& pick(const T (&values)[N], size_t k) {
  return values[k % N];
}

size_t variants_of(std::string_view sig) {
  size_t n = 2;
  for (char letter : sig) {
    switch (letter) {
      case 'f': case 'F': case 'M': n = std::max(n, std::size(kFloatBits)); break;
      case 'd': case 'N': n = std::max(n, std::size(kDoubleBits)); break;
      case 'p': n = std::max(n, std::size(kModes)); break;
      case 'e': n = std::max(n, std::size(kEnums)); break;
      case 'b': n = std::max(n, std::size(kBits)); break;
      default: n = std::max<size_t>(n, 6); break;
    }
  }
  return n;
}

Arg edge_arg(char letter, size_t k) {
  const ArgKind kind = kind_of_letter(letter);
  switch (letter) {
    case 'p': return Arg::make_uint(kind, pick(kModes, k));
    case 'k': return Arg::make_uint(kind, pick(kFactors, k));
    case 'e': return Arg::make_uint(kind, pick(kEnums, k));
    case 'b': return Arg::make_uint(kind, pick(kBits, k));
    case 'z': return Arg::make_uint(kind, pick(kBools, k));
    case 'c': return Arg::make_int(kind, pick(kBytes, k));
    case 'C': return Arg::make_uint(kind, pick(kUBytes, k));
    case 's': return Arg::make_int(kind, pick(kShorts, k));
    case 'S': return Arg::make_uint(kind, pick(kUShorts, k));
    case 'i': case 'I': return Arg::make_int(kind, pick(kInts, k));
    case 'u': return Arg::make_uint(kind, pick(kUInts, k));
    case 'f': case 'F': case 'M': return Arg::make_float(std::bit_cast<float>(pick(kFloatBits, k)));
    case 'd': case 'N': return Arg::make_double(std::bit_cast<double>(pick(kDoubleBits, k)));
    case 'r': return Arg::make_ref(pick(kRefs, k));
  }
  return {};
}

std::vector<uint32_t> list_pnames(CallId id) {
  std::vector<uint32_t> v;
  for (uint32_t e : kEnumValues)
    if (list_length(id, e) && std::find(v.begin(), v.end(), e) == v.end()) v.push_back(e);
  return v;
}

Call edge_call(CallId id, size_t variant) {
  Call c;
  c.id = id;
  const std::string_view sig = call_info(id).signature;
  for (size_t a = 0; a < sig.size(); ++a) {
    const char letter = sig[a];
    if (letter == 'F' || letter == 'I') {
      const auto pnames = list_pnames(id);
      c.args[c.argc - 1] = Arg::make_uint(ArgKind::Enum, pnames[variant % pnames.size()]);
      const size_t n = *list_length(id, c.args[c.argc - 1].as_enum());
      for (size_t k = 0; k < n; ++k) c.push(edge_arg(letter, variant + 3 * k));
    } else if (letter == 'M' || letter == 'N') {
      for (size_t k = 0; k < 16; ++k) c.push(edge_arg(letter, variant + k));
    } else {
      c.push(edge_arg(letter, variant + a));
    }
  }
  return c;
}

template <typename T>
Call block(uint32_t id, ElemType type, std::initializer_list<T> values) {
  std::vector<T> v(values);
  return make_data(id, type, v.data(), v.size() * sizeof(T));
}

void add_data_blocks(std::vector<Call>& calls) {
  calls.push_back(block<uint8_t>(1, ElemType::U8, {0, 1, 127, 128, 255, 7, 8, 9, 10, 11, 12, 13, 14}));
  calls.push_back(block<int8_t>(2, ElemType::I8, {-128, -1, 0, 1, 127}));
  calls.push_back(block<uint16_t>(3, ElemType::U16, {0, 65535, 256}));
  calls.push_back(block<int16_t>(4, ElemType::I16, {-32768, 32767, -1}));
  calls.push_back(block<uint32_t>(5, ElemType::U32, {0, 0xFFFFFFFF, 0x80000000}));
  calls.push_back(block<int32_t>(6, ElemType::I32, {std::numeric_limits<int32_t>::min(),
                                                    std::numeric_limits<int32_t>::max(), 0}));
  std::vector<float> f;
  for (uint32_t b : kFloatBits) f.push_back(std::bit_cast<float>(b));
  calls.push_back(make_data(7, ElemType::F32, f.data(), f.size() * sizeof(float)));
  std::vector<double> d;
  for (uint64_t b : kDoubleBits) d.push_back(std::bit_cast<double>(b));
  calls.push_back(make_data(0xFFFFFFFF, ElemType::F64, d.data(), d.size() * sizeof(double)));
  calls.push_back(make_data(9, ElemType::F32, nullptr, 0));  // an empty block
  calls.push_back(block<uint8_t>(1, ElemType::U8, {42}));   // replaces block 1
}

Call unmodelled(const std::string& name) {
  Call c;
  c.id = CallId::unmodelled;
  c.data.assign(name.begin(), name.end());
  return c;
}

}  // namespace

std::vector<Call> every_call_trace() {
  std::vector<Call> calls;
  calls.push_back(make_call(CallId::window, {1, 16384}));
  calls.push_back(make_call(CallId::window, {640, 480}));
  add_data_blocks(calls);
  calls.push_back(unmodelled("glXSwapBuffers"));
  calls.push_back(unmodelled(std::string(255, 'x')));
  calls.push_back(unmodelled("!\"$%&'()*+,-./:;<=>?@[\\]^_`{|}~"));
  for (size_t k = 0; k < kCallCount; ++k) {
    const auto id = static_cast<CallId>(k);
    if (id == CallId::window || id == CallId::data || id == CallId::unmodelled) continue;
    const size_t n = variants_of(call_info(id).signature);
    for (size_t v = 0; v < n; ++v) calls.push_back(edge_call(id, v));
  }
  calls.push_back(make_call(CallId::present));
  return calls;
}

}  // namespace gfx::trace::test
