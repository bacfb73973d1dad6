// Reader of the .gtr text form (FORMAT.md). A lexer scans tokens in place in
// the FileSource buffer (string_views, no copies), so a line of any length,
// even megabytes, streams through the fixed buffer; a parser types each
// token by the call's signature letter. Errors say FILE:LINE:COL with the
// column of the offending token.
#include <array>
#include <bit>
#include <cstring>
#include <fmt/format.h>
#include <limits>

#include "number_text.h"
#include "trace_format.h"
#include "trace_readers.h"

namespace gfx::trace {
namespace {

static_assert(std::endian::native == std::endian::little, "data blocks are stored little-endian");

enum CharClass : uint8_t { kWord = 0, kBlank = 1, kNewline = 2, kHash = 3 };
constexpr std::array<uint8_t, 256> kClass = [] {
  std::array<uint8_t, 256> t{};
  for (unsigned char c : {' ', '\t', '\r', '\v', '\f'}) t[c] = kBlank;
  t['\n'] = kNewline;
  t['#'] = kHash;
  return t;
}();

struct Token {
  enum Kind : uint8_t { Word, Eol, Eof };
  Kind kind = Eof;
  std::string_view text;
  uint64_t line = 0;
  uint64_t col = 0;
  bool word() const { return kind == Word; }
};

// Where a token was, kept after the buffer has moved on.
struct Pos {
  uint64_t line, col;
  explicit Pos(const Token& t) : line(t.line), col(t.col) {}
};

struct IntRange {
  int64_t lo, hi;
};
IntRange int_range(char letter) {
  switch (letter) {
    case 'c': return {-128, 127};
    case 'C': case 'z': return {0, 255};
    case 's': return {-32768, 32767};
    case 'S': return {0, 65535};
    case 'u': return {0, std::numeric_limits<uint32_t>::max()};
    default: return {std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max()};
  }
}

IntRange elem_range(ElemType t) {
  switch (t) {
    case ElemType::U8: return {0, 255};
    case ElemType::I8: return {-128, 127};
    case ElemType::U16: return {0, 65535};
    case ElemType::I16: return {-32768, 32767};
    case ElemType::U32: return {0, std::numeric_limits<uint32_t>::max()};
    default: return {std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max()};
  }
}

std::string enum_spelling(uint32_t v) {
  const auto n = enum_name(v);
  return n.empty() ? fmt::format("0x{:X}", v) : std::string(n);
}

class TextReader final : public TraceReader {
 public:
  explicit TextReader(std::unique_ptr<FileSource> src) : src_(std::move(src)) {
    p_ = src_->begin();
    read_header();
  }

  bool next(Call& out) override {
    for (;;) {
      const Token t = next_token();
      if (t.kind == Token::Eof) return false;
      if (t.kind == Token::Eol) continue;
      parse_call(t, out);
      return true;
    }
  }

  TraceFormat format() const override { return TraceFormat::Text; }
  const std::string& path() const override { return src_->path(); }
  uint64_t bytes_consumed() const override { return src_->offset_of(p_); }
  uint64_t file_size() const override { return src_->file_size(); }

 private:
  // ---- lexer ----
  uint64_t col_of(const uint8_t* p) const { return src_->offset_of(p) - line_start_ + 1; }

  void refill_from(const uint8_t* keep) {
    src_->refill(keep);
    p_ = src_->begin();
  }

  Token next_token() {
    for (;;) {
      while (kClass[*p_] == kBlank) ++p_;
      if (p_ == src_->end()) {
        if (src_->at_eof()) return Token{Token::Eof, {}, line_, col_of(p_)};
        refill_from(p_);
        continue;
      }
      if (*p_ == '\n') {
        Token t{Token::Eol, {}, line_, col_of(p_)};
        ++p_;
        ++line_;
        line_start_ = src_->offset_of(p_);
        return t;
      }
      if (*p_ == '#') {
        skip_comment();
        continue;
      }
      return scan_word();
    }
  }

  void skip_comment() {
    for (;;) {
      const auto* nl = static_cast<const uint8_t*>(
          std::memchr(p_, '\n', static_cast<size_t>(src_->end() - p_)));
      if (nl) {
        p_ = nl;
        return;
      }
      p_ = src_->end();
      if (src_->at_eof()) return;
      refill_from(p_);
    }
  }

  Token scan_word() {
    const uint8_t* s = p_;
    for (;;) {
      while (kClass[*p_] == kWord) ++p_;
      const size_t len = static_cast<size_t>(p_ - s);
      if (len > kMaxTextToken)
        fail(line_, col_of(s), fmt::format("token longer than {} bytes", kMaxTextToken));
      if (p_ != src_->end() || src_->at_eof()) break;
      // The word may go on past the buffer: keep it and read more.
      src_->refill(s);
      s = src_->begin();
      p_ = s + len;
    }
    return Token{Token::Word,
                 std::string_view(reinterpret_cast<const char*>(s), static_cast<size_t>(p_ - s)),
                 line_, col_of(s)};
  }

  // ---- errors ----
  [[noreturn]] void fail(uint64_t line, uint64_t col, std::string_view what) const {
    throw TraceError(fmt::format("{}:{}:{}: error: {}", src_->path(), line, col, what));
  }
  [[noreturn]] void fail(const Token& t, std::string_view what) const { fail(t.line, t.col, what); }
  [[noreturn]] void fail(const Pos& p, std::string_view what) const { fail(p.line, p.col, what); }

  // ---- header ----
  void read_header() {
    constexpr std::string_view kExpected = "expected the header line 'gfxtrace 1'";
    const Token magic = next_token();
    if (!magic.word() || magic.line != 1 || magic.col != 1 || magic.text != "gfxtrace")
      fail(1, 1, kExpected);
    const Token version = next_token();
    if (!version.word() || version.line != 1) fail(magic.line, magic.col + 8, kExpected);
    if (version.text.find_first_not_of("0123456789") != std::string_view::npos)
      fail(version, kExpected);
    if (version.text != "1")
      fail(version, fmt::format("unsupported trace version {} (this gfxsim reads version {})",
                                version.text, kTextVersion));
    const Token rest = next_token();
    if (rest.word()) fail(rest, kExpected);
  }

  // ---- calls ----
  void parse_call(const Token& name, Call& out) {
    const auto id = call_from_name(name.text);
    if (!id) fail(name, unknown_call_message(name.text));
    out.id = *id;
    out.argc = 0;
    out.source_pos = name.line;
    out.data_id = 0;
    out.data_type = ElemType::U8;
    out.data.clear();
    switch (*id) {
      case CallId::data: parse_data(out); break;
      case CallId::unmodelled: parse_unmodelled(out); break;
      default: parse_args(out); break;
    }
  }

  static std::string unknown_call_message(std::string_view word) {
    if (text::looks_numeric(word))
      return fmt::format("expected a call name, got {}", text::quote(word));
    const auto near = nearest_name(word, NameKind::Call);
    if (near.empty()) return fmt::format("unknown call {}", text::quote(word));
    return fmt::format("unknown call {} (did you mean {}?)", text::quote(word), near);
  }

  void parse_args(Call& out) {
    const CallInfo& info = call_info(out.id);
    for (char letter : info.signature) {
      if (letter == 'F' || letter == 'I') {
        parse_list(out, letter);
        return;  // a list is always the last argument
      }
      const size_t n = (letter == 'M' || letter == 'N') ? 16 : 1;
      for (size_t k = 0; k < n; ++k) {
        const Token t = next_token();
        if (!t.word()) too_few(out, t);
        out.push(parse_arg(out, letter, t));
        if (out.id == CallId::window) check_window_side(out.args[out.argc - 1], t);
      }
    }
    expect_end(out.argc, [&](size_t got) {
      return fmt::format("{} takes {} arguments, got {}", info.name, out.argc, got);
    });
  }

  [[noreturn]] void too_few(const Call& out, const Token& at) const {
    const CallInfo& info = call_info(out.id);
    size_t fixed = 0;
    bool list = false;
    for (char letter : info.signature) {
      if (letter == 'F' || letter == 'I') list = true;
      else fixed += (letter == 'M' || letter == 'N') ? 16 : 1;
    }
    const size_t got = out.argc;
    if (list)
      fail(at, fmt::format("{} takes at least {} arguments, got {}", info.name, fixed + 1, got));
    fail(at, fmt::format("{} takes {} argument{}, got {}", info.name, fixed, fixed == 1 ? "" : "s",
                         got));
  }

  void parse_list(Call& out, char letter) {
    const CallInfo& info = call_info(out.id);
    const uint32_t pname = out.args[out.argc - 1].as_enum();
    const auto n = list_length(out.id, pname);
    if (!n)
      fail(last_arg_, fmt::format("{} does not take the parameter {}", info.name,
                                  enum_spelling(pname)));
    const size_t first = out.argc;
    for (size_t k = 0; k < *n; ++k) {
      const Token t = next_token();
      if (!t.word())
        fail(t, fmt::format("{} {} takes {} value{}, got {}", info.name, enum_spelling(pname), *n,
                            *n == 1 ? "" : "s", k));
      out.push(parse_arg(out, letter, t));
    }
    expect_end(out.argc, [&](size_t got) {
      return fmt::format("{} {} takes {} value{}, got {}", info.name, enum_spelling(pname), *n,
                         *n == 1 ? "" : "s", got - first);
    });
  }

  // After the last argument: the line must end. `message(total)` words the
  // error, given how many arguments the line really has.
  template <typename Message>
  void expect_end(size_t have, Message&& message) {
    const Token t = next_token();
    if (!t.word()) return;
    const Pos at(t);
    size_t got = have + 1;
    for (Token more = next_token(); more.word(); more = next_token()) ++got;
    fail(at, message(got));
  }

  void check_window_side(const Arg& a, const Token& t) const {
    if (a.i < 1 || a.i > kMaxWindowSize)
      fail(t, fmt::format("window size must be 1..{} pixels a side, got {}", kMaxWindowSize, a.i));
  }

  Arg parse_arg(const Call& out, char letter, const Token& t) {
    last_arg_ = Pos(t);
    err_.clear();
    switch (letter) {
      case 'p': case 'k': case 'e':
        return Arg::make_uint(kind_of_letter(letter), parse_enum(out, t));
      case 'b': return Arg::make_uint(ArgKind::Bitfield, parse_bitfield(out, t));
      case 'z': return Arg::make_uint(ArgKind::Bool, parse_bool(out, t));
      case 'f': case 'F': case 'M': {
        float v;
        if (!text::parse_float(t.text, "GLfloat", v, err_)) arg_fail(out, t);
        return Arg::make_float(v);
      }
      case 'd': case 'N': {
        double v;
        if (!text::parse_double(t.text, "GLdouble", v, err_)) arg_fail(out, t);
        return Arg::make_double(v);
      }
      case 'r': return Arg::make_ref(parse_ref(out, t));
      default: break;
    }
    const IntRange r = int_range(letter);
    int64_t v;
    if (!text::parse_integer(t.text, r.lo, r.hi, type_name_of_letter(letter), v, err_))
      arg_fail(out, t);
    const ArgKind kind = kind_of_letter(letter);
    if (letter == 'C' || letter == 'S' || letter == 'u') return Arg::make_uint(kind, static_cast<uint64_t>(v));
    return Arg::make_int(kind, v);
  }

  [[noreturn]] void arg_fail(const Call& out, const Token& t) const {
    fail(t, fmt::format("{} argument {}: {}", call_info(out.id).name, out.argc + 1, err_));
  }

  uint32_t parse_enum(const Call& out, const Token& t) {
    if (t.text.substr(0, 3) == "GL_") {
      if (const auto v = enum_from_name(t.text)) return *v;
      const auto near = nearest_name(t.text, NameKind::Enum);
      err_ = near.empty() ? fmt::format("unknown enum {}", text::quote(t.text))
                          : fmt::format("unknown enum {} (did you mean {}?)", text::quote(t.text), near);
      arg_fail(out, t);
    }
    if (!text::looks_numeric(t.text)) {
      err_ = fmt::format("expected a GL enum name (GL_...) or a number, got {}", text::quote(t.text));
      arg_fail(out, t);
    }
    int64_t v;
    if (!text::parse_integer(t.text, 0, std::numeric_limits<uint32_t>::max(), "GLenum", v, err_))
      arg_fail(out, t);
    return static_cast<uint32_t>(v);
  }

  uint32_t parse_bitfield(const Call& out, const Token& t) {
    uint32_t bits = 0;
    std::string_view rest = t.text;
    for (;;) {
      const size_t bar = rest.find('|');
      const std::string_view term = rest.substr(0, bar);
      if (term.empty()) {
        err_ = fmt::format("expected bit names or numbers joined by '|', got {}", text::quote(t.text));
        arg_fail(out, t);
      }
      if (term.substr(0, 3) == "GL_") {
        const auto b = bit_from_name(term);
        if (!b) {
          const auto near = nearest_name(term, NameKind::Bit);
          err_ = near.empty() ? fmt::format("unknown bit name {}", text::quote(term))
                              : fmt::format("unknown bit name {} (did you mean {}?)", text::quote(term), near);
          arg_fail(out, t);
        }
        bits |= *b;
      } else {
        int64_t v;
        if (!text::parse_integer(term, 0, std::numeric_limits<uint32_t>::max(), "GLbitfield", v, err_))
          arg_fail(out, t);
        bits |= static_cast<uint32_t>(v);
      }
      if (bar == std::string_view::npos) return bits;
      rest = rest.substr(bar + 1);
    }
  }

  uint32_t parse_bool(const Call& out, const Token& t) {
    if (t.text == "GL_TRUE") return 1;
    if (t.text == "GL_FALSE") return 0;
    if (!text::looks_numeric(t.text)) {
      err_ = fmt::format("expected GL_TRUE, GL_FALSE or a number 0..255, got {}", text::quote(t.text));
      arg_fail(out, t);
    }
    int64_t v;
    if (!text::parse_integer(t.text, 0, 255, "GLboolean", v, err_)) arg_fail(out, t);
    return static_cast<uint32_t>(v);
  }

  DataRef parse_ref(const Call& out, const Token& t) {
    if (t.text == "null") return {};
    const auto bad = [&] {
      err_ = fmt::format("expected a data reference (@ID, @ID+OFFSET or null), got {}",
                         text::quote(t.text));
      arg_fail(out, t);
    };
    const auto digits = [](std::string_view s) {
      return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
    };
    if (t.text.empty() || t.text[0] != '@') bad();
    const std::string_view body = t.text.substr(1);
    const size_t plus = body.find('+');
    const std::string_view id_text = body.substr(0, plus);
    const std::string_view offset_text =
        plus == std::string_view::npos ? std::string_view("0") : body.substr(plus + 1);
    if (!digits(id_text) || !digits(offset_text)) bad();
    int64_t id, offset;
    std::string ignored;
    if (!text::parse_integer(id_text, 1, std::numeric_limits<uint32_t>::max(), "", id, ignored)) {
      err_ = fmt::format("data block id must be 1..4294967295 in {}", text::quote(t.text));
      arg_fail(out, t);
    }
    if (!text::parse_integer(offset_text, 0, std::numeric_limits<uint32_t>::max(), "", offset, ignored)) {
      err_ = fmt::format("data offset must be 0..4294967295 in {}", text::quote(t.text));
      arg_fail(out, t);
    }
    return DataRef{static_cast<uint32_t>(id), static_cast<uint32_t>(offset)};
  }

  // ---- unmodelled NAME ----
  void parse_unmodelled(Call& out) {
    const Token t = next_token();
    if (!t.word()) fail(t, "unmodelled takes 1 argument (the recorded call's name), got 0");
    if (!valid_unmodelled_name(t.text))
      fail(t, fmt::format("unmodelled call name must be 1..{} printable ASCII bytes, got {}",
                          kMaxUnmodelledName, text::quote(t.text)));
    out.data.assign(t.text.begin(), t.text.end());
    expect_end(1, [](size_t got) {
      return fmt::format("unmodelled takes 1 argument (the recorded call's name), got {}", got);
    });
  }

  // ---- data ID TYPE COUNT, then COUNT values ----
  void parse_data(Call& out) {
    constexpr std::string_view kUsage = "data takes 3 arguments (ID TYPE COUNT)";
    const Token tid = next_token();
    if (!tid.word()) fail(tid, fmt::format("{}, got 0", kUsage));
    int64_t id;
    if (!text::parse_integer(tid.text, 1, std::numeric_limits<uint32_t>::max(), "", id, err_))
      fail(tid, fmt::format("data block id must be 1..4294967295, got {}", text::quote(tid.text)));
    const Token ttype = next_token();
    if (!ttype.word()) fail(ttype, fmt::format("{}, got 1", kUsage));
    const auto type = elem_from_name(ttype.text);
    if (!type)
      fail(ttype, fmt::format("unknown data element type {} (expected u8 i8 u16 i16 u32 i32 f32 f64)",
                              text::quote(ttype.text)));
    const Token tcount = next_token();
    if (!tcount.word()) fail(tcount, fmt::format("{}, got 2", kUsage));
    int64_t count;
    if (!text::parse_integer(tcount.text, 0, std::numeric_limits<int64_t>::max(), "", count, err_))
      fail(tcount, fmt::format("data value count must be a number >= 0, got {}", text::quote(tcount.text)));
    const size_t esize = elem_size(*type);
    if (static_cast<uint64_t>(count) > kMaxDataBlockBytes / esize)
      fail(tcount, fmt::format("data {}: {} {} values would be over the 1 GiB block limit", id, count,
                               elem_name(*type)));
    const Pos header(tid);
    expect_end(3, [&](size_t got) { return fmt::format("{}, got {}", kUsage, got); });
    out.data_id = static_cast<uint32_t>(id);
    out.data_type = *type;
    read_values(out, static_cast<uint64_t>(count), header);
  }

  void read_values(Call& out, uint64_t count, const Pos& header) {
    const size_t esize = elem_size(out.data_type);
    const uint64_t bytes = count * esize;
    const auto short_of = [&](const Token& t, uint64_t got) {
      fail(t, fmt::format("data {} (line {}) expects {} values, got {}", out.data_id, header.line,
                          count, got));
    };
    size_t pos = 0;
    for (uint64_t k = 0; k < count; ++k) {
      Token t = next_token();
      while (t.kind == Token::Eol) t = next_token();
      if (!t.word() || !text::looks_numeric(t.text)) short_of(t, k);
      // Grow as values arrive: a hostile COUNT must not allocate up front.
      if (pos + esize > out.data.size())
        out.data.resize(static_cast<size_t>(std::min<uint64_t>(bytes, std::max<size_t>(2 * out.data.size(), 4096))));
      parse_value(out, t, out.data.data() + pos, k);
      pos += esize;
    }
    out.data.resize(pos);
    if (count == 0) return;
    const Token after = next_token();
    if (after.word())
      fail(after, fmt::format("data {} (line {}) has more than {} values", out.data_id, header.line, count));
  }

  void parse_value(const Call& out, const Token& t, uint8_t* dst, uint64_t index) {
    err_.clear();
    const std::string_view type = elem_name(out.data_type);
    bool ok = true;
    switch (out.data_type) {
      case ElemType::F32: {
        float v;
        ok = text::parse_float(t.text, type, v, err_);
        std::memcpy(dst, &v, sizeof v);
        break;
      }
      case ElemType::F64: {
        double v;
        ok = text::parse_double(t.text, type, v, err_);
        std::memcpy(dst, &v, sizeof v);
        break;
      }
      default: {
        const IntRange r = elem_range(out.data_type);
        int64_t v = 0;
        ok = text::parse_integer(t.text, r.lo, r.hi, type, v, err_);
        std::memcpy(dst, &v, elem_size(out.data_type));  // little-endian: the low bytes
        break;
      }
    }
    if (!ok) fail(t, fmt::format("data {} value {}: {}", out.data_id, index + 1, err_));
  }

  std::unique_ptr<FileSource> src_;
  const uint8_t* p_ = nullptr;
  uint64_t line_ = 1;
  uint64_t line_start_ = 0;  // file offset of the current line's first byte
  Pos last_arg_{Token{}};    // the argument parsed last (a list's pname)
  std::string err_;          // reused: what a number parser found wrong
};

}  // namespace

std::unique_ptr<TraceReader> make_text_reader(std::unique_ptr<FileSource> src) {
  return std::make_unique<TextReader>(std::move(src));
}

}  // namespace gfx::trace
