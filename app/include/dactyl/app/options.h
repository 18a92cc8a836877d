// SPDX-License-Identifier: MIT
// Command-line parsing shared by dactyl, dactyl-play and dactyl-editor:
// one number parser, and the options the programs have in common parsed
// one way, with one range and one message each.
#ifndef DACTYL_APP_OPTIONS_H_
#define DACTYL_APP_OPTIONS_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dactyl/gl/camera.h"

namespace dactyl::app {

// Command-line words split into positional arguments and --options.
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  // "--speed" -> "2".
  bool help = false;

  bool Has(const std::string& option) const { return options.count(option) > 0; }
  std::string Get(const std::string& option, const std::string& fallback = "") const;
};

// Splits argv[first..] into Args. `with_value` lists the options that take a
// value; `flags` those that do not. On an unknown option or a missing value
// prints a message naming it and returns false.
bool ParseArgs(int argc, char** argv, int first, const std::vector<std::string>& with_value,
               const std::vector<std::string>& flags, Args* args);

// Exit codes.
inline constexpr int kExitOk = 0;
inline constexpr int kExitProblems = 1;  // The data has errors.
inline constexpr int kExitUsage = 2;     // The command line is wrong.

// The number parsers take what a person types and nothing else: a sign,
// decimal digits and (for ParseNumber) a fraction and an exponent, as "2",
// "-0.5", "1e3". Hexadecimal ("0x10", "0x1p0"), "inf", "nan", spaces and
// trailing characters, which strtof and sscanf accept, are refused. Each
// returns false and leaves `value` alone when `text` is refused or outside
// [lo, hi].

// All of `text` as a decimal number in [lo, hi].
bool ParseNumber(const std::string& text, float lo, float hi, float* value);
// All of `text` as a whole decimal number in [lo, hi]: "25", never "25.0",
// "1e9" (refused, not cut to 1) or a number past the int range.
bool ParseInteger(const std::string& text, int lo, int hi, int* value);
// "WIDTHxHEIGHT" (or "WIDTHXHEIGHT") with both whole numbers in [min, max].
bool ParseSize(const std::string& text, int min, int max, int* width, int* height);

// The value of `option` when it is given, parsed by ParseNumber or
// ParseInteger. True when the option is absent (`value` untouched) or
// parses; otherwise prints "PROGRAM: --speed takes a number from 0.1 to 10,
// not 'x'" (or "takes a whole number") and returns false.
bool NumberOption(const Args& args, const std::string& option, float lo, float hi, float* value,
                  const char* program = "dactyl");
bool IntegerOption(const Args& args, const std::string& option, int lo, int hi, int* value,
                   const char* program = "dactyl");

// The options the programs share. Each is true when the option is absent
// (the value untouched) or valid; otherwise it prints
// "PROGRAM: --OPTION ..." naming what it takes and what was given, and is
// false (the caller exits with kExitUsage).
//
// --speed S: the spelling speed factor, kMinSpeed..kMaxSpeed (0.1..10).
bool SpeedOption(const Args& args, float* speed, const char* program);
// --view NAME: viewer, signer, side or top (gl::ParseView); `view` is set
// when the option is given.
bool ViewOption(const Args& args, std::optional<gl::View>* view, const char* program);
// --frames N for the desktop programs' scripted runs: 1..1,000,000.
bool FramesOption(const Args& args, int* frames, const char* program);
// --size WxH: whole numbers from `min_width` x `min_height` to 8192x8192.
bool SizeOption(const Args& args, int min_width, int min_height, int* width, int* height,
                const char* program);
// --fps N: 1..`max`.
bool FpsOption(const Args& args, int max, int* fps, const char* program);
// --samples N for the desktop programs' windows: multisampling, 0 (off),
// 2, 4, 8 (the default) or 16 samples a pixel. On a machine without a GPU
// (Mesa's llvmpipe) 0 draws a frame two to three times faster.
inline constexpr int kDefaultSamples = 8;
bool SamplesOption(const Args& args, int* samples, const char* program);

// Which hand is drawn and exported: the skinned hand (by default the
// bundled skin, or --hand FILE.glb with its --hand-map FILE.json), or the
// rigid segments (--mesh segments).
struct HandMeshChoice {
  bool segments = false;
  std::string hand;      // --hand: a rigged glTF hand; empty: the bundled skin.
  std::string hand_map;  // --hand-map: its mapping file.
};
// --mesh skin|segments, --hand FILE, --hand-map FILE (the options a
// program takes them with must be in its ParseArgs lists). False, with a
// message, on another --mesh value, --hand-map without --hand, or --hand
// with --mesh segments.
bool HandMeshOptions(const Args& args, HandMeshChoice* choice, const char* program);

}  // namespace dactyl::app

#endif  // DACTYL_APP_OPTIONS_H_
