// Number spellings of the .gtr text form: parsing with exact range checks,
// and printing that gives back every bit on reading (NaN payloads, -0,
// denormals included). std::from_chars / fmt do the conversions: both are
// correctly rounded and locale-free, so text round-trips bit for bit.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace gfx::trace::text {

// Decimal with an optional sign, or 0xHEX (also signed), within [lo, hi].
// On failure returns false and sets `error` to what was wrong ("value 300
// does not fit in GLubyte"); `type` names the type in that message.
bool parse_integer(std::string_view tok, int64_t lo, int64_t hi, std::string_view type,
                   int64_t& out, std::string& error);

// Decimal or exponent form, inf, -inf, nan, -nan, or nan:0xBITS (the whole
// bit pattern of a NaN). A finite value that does not fit the type (or would
// round to zero) is an error naming `type`.
bool parse_float(std::string_view tok, std::string_view type, float& out, std::string& error);
bool parse_double(std::string_view tok, std::string_view type, double& out, std::string& error);

// True when `tok` is spelled like a number (so an error about it is a bad
// number rather than a misplaced word).
bool looks_numeric(std::string_view tok);

// Canonical spellings: shortest decimal that reads back to the same value;
// the quiet NaN is `nan` (`-nan` with the sign bit), any other NaN nan:0xBITS.
void append_float(std::string& out, float v);
void append_double(std::string& out, double v);
void append_int(std::string& out, int64_t v);
void append_uint(std::string& out, uint64_t v);
void append_hex(std::string& out, uint64_t v);  // 0x1A2B

// `tok` in single quotes for an error message: non-printable bytes as \xNN,
// cut after 40 bytes.
std::string quote(std::string_view tok);

}  // namespace gfx::trace::text
