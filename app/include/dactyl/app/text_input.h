// SPDX-License-Identifier: MIT
// The text a command spells: --file, --text and positional words.
#ifndef DACTYL_APP_TEXT_INPUT_H_
#define DACTYL_APP_TEXT_INPUT_H_

#include <string>

#include "dactyl/app/options.h"
#include "dactyl/motion/speller.h"

namespace dactyl::app {

// The longest text a command spells (from a file and the command line
// together): 256 KB, about 250,000 letters or 20 hours of fingerspelling.
// Its timeline takes about 100 MB; a longer text is refused with a message
// rather than exhausting memory.
inline constexpr size_t kMaxTextBytes = 256u << 10;

// Appends, separated by spaces, the contents of --file, then --text, then
// the positional arguments from `first_positional` on. False after printing
// a message naming the file when it cannot be read or the text is longer
// than kMaxTextBytes.
bool GatherText(const Args& args, size_t first_positional, std::string* text);

// How a skipped stretch of `text` is printed ("skipped 'X' at byte N"): a
// stretch that is not UTF-8 as \x??, control characters as \xNN (they
// would forge output lines), and a stretch longer than 32 bytes (a letter
// with 100,000 combining marks) cut at a character's start with its length.
std::string ShownSkippedText(const std::string& text, size_t offset, size_t length,
                             bool invalid_utf8);

// The line every command prints for a stretch of `text` the speller
// skipped: "skipped 'X' at byte N: not in the alphabet" (or "letter failed
// to load", "invalid UTF-8"), X as ShownSkippedText shows it.
std::string SkippedTextLine(const std::string& text, const SkippedText& skipped);

}  // namespace dactyl::app

#endif  // DACTYL_APP_TEXT_INPUT_H_
