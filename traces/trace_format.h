// Constants and limits shared by the .gtr (text) and .gtrb (binary) readers
// and writers. FORMAT.md documents every one of them; change both together.
//
// The limits exist so that a hostile or corrupt file cannot make a reader
// allocate without bound: each is far above what a real GL 1.x trace needs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "call.h"

namespace gfx::trace {

inline constexpr uint32_t kTextVersion = 1;
inline constexpr uint16_t kBinaryVersion = 1;
inline constexpr char kBinaryMagic[4] = {'G', 'T', 'R', 'B'};
// The record id that ends a .gtrb file, so that a file cut short at a record
// boundary is still recognised as truncated. calls.def will never grow this far.
inline constexpr uint16_t kBinaryEndRecord = 0xFFFF;

// One data block holds at most this many bytes (both forms).
inline constexpr uint64_t kMaxDataBlockBytes = uint64_t{1} << 30;
// `window W H`: each side 1..kMaxWindowSize pixels.
inline constexpr int64_t kMaxWindowSize = 16384;
// `unmodelled NAME`: 1..kMaxUnmodelledName bytes of printable ASCII other
// than '#', so that the name is one token in the text form.
inline constexpr size_t kMaxUnmodelledName = 255;
// No token of the text form may be longer (the longest real one is a GL
// enum name of about 40 bytes).
inline constexpr size_t kMaxTextToken = 4096;

// The buffer both readers stream through: memory stays at this size (plus
// the largest data block) however long the trace is.
inline constexpr size_t kReadBufferSize = size_t{1} << 20;

bool valid_unmodelled_name(std::string_view name);

// The C type an argument letter of calls.def stands for ("GLfloat", ...).
std::string_view type_name_of_letter(char letter);

// Number of argument values `call` must carry: signature letters, lists
// expanded by list_length, matrices as 16. nullopt if a list's pname has no
// length for this call (or argc is too short to hold the pname).
std::optional<size_t> expected_argc(const Call& call);

// What is wrong with `call` for a writer (a value out of its type's range, a
// wrong argument count, a bad data block, ...), or nullopt when it can be
// written and read back unchanged in both forms.
std::optional<std::string> problem_with(const Call& call);

}  // namespace gfx::trace
