// SPDX-License-Identifier: MIT
#include "dactyl/app/options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "dactyl/motion/speller.h"

namespace dactyl::app {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// The length of the run of digits at `text[at]`.
size_t Digits(const std::string& text, size_t at) {
  size_t n = 0;
  while (at + n < text.size() && IsDigit(text[at + n])) ++n;
  return n;
}

// True when all of `text` is [+-]digits, with `decimal` also
// [+-](digits[.digits] | .digits)[(e|E)[+-]digits]: what a person types,
// never hexadecimal, "inf", "nan" or spaces, which strtof also takes.
bool IsPlainNumber(const std::string& text, bool decimal) {
  size_t at = text.empty() || (text[0] != '+' && text[0] != '-') ? 0 : 1;
  const size_t whole = Digits(text, at);
  at += whole;
  size_t fraction = 0;
  if (decimal && at < text.size() && text[at] == '.') {
    fraction = Digits(text, ++at);
    at += fraction;
  }
  if (whole + fraction == 0) return false;
  if (decimal && at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
    ++at;
    if (at < text.size() && (text[at] == '+' || text[at] == '-')) ++at;
    const size_t exponent = Digits(text, at);
    if (exponent == 0) return false;
    at += exponent;
  }
  return at == text.size();
}

// `text` without a leading '+', which std::from_chars does not take.
const char* FromCharsStart(const std::string& text) {
  return text.c_str() + (!text.empty() && text[0] == '+');
}

// The shortest way to write a bound: "0.1", "120", "1000000".
std::string Bound(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.7g", v);
  return s;
}

}  // namespace

std::string Args::Get(const std::string& option, const std::string& fallback) const {
  const auto it = options.find(option);
  return it == options.end() ? fallback : it->second;
}
bool ParseArgs(int argc, char** argv, int first, const std::vector<std::string>& with_value,
               const std::vector<std::string>& flags, Args* args) {
  auto listed = [](const std::vector<std::string>& list, const std::string& s) {
    for (const std::string& item : list) {
      if (item == s) return true;
    }
    return false;
  };
  bool only_positional = false;
  for (int i = first; i < argc; ++i) {
    std::string word = argv[i];
    if (only_positional || word.size() < 2 || word[0] != '-') {
      args->positional.push_back(word);
      continue;
    }
    if (word == "--") {
      only_positional = true;
      continue;
    }
    if (word == "-h" || word == "--help") {
      args->help = true;
      continue;
    }
    std::string value;
    const size_t equals = word.find('=');
    const bool inline_value = equals != std::string::npos;
    if (inline_value) {
      value = word.substr(equals + 1);
      word = word.substr(0, equals);
    }
    if (listed(flags, word) && !inline_value) {
      args->options[word] = "";
    } else if (listed(with_value, word)) {
      if (!inline_value) {
        if (i + 1 >= argc) {
          std::fprintf(stderr, "dactyl: option %s needs a value\n", word.c_str());
          return false;
        }
        value = argv[++i];
      }
      args->options[word] = value;
    } else {
      std::fprintf(stderr, "dactyl: unknown option '%s' (see --help)\n", word.c_str());
      return false;
    }
  }
  return true;
}

bool ParseNumber(const std::string& text, float lo, float hi, float* value) {
  if (!IsPlainNumber(text, true)) return false;
  float v = 0;
  const char* end = text.c_str() + text.size();
  const std::from_chars_result r = std::from_chars(FromCharsStart(text), end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v) || !(v >= lo && v <= hi)) {
    return false;
  }
  *value = v;
  return true;
}

bool ParseInteger(const std::string& text, int lo, int hi, int* value) {
  if (!IsPlainNumber(text, false)) return false;
  long long v = 0;
  const char* end = text.c_str() + text.size();
  const std::from_chars_result r = std::from_chars(FromCharsStart(text), end, v);
  if (r.ec != std::errc() || r.ptr != end || v < lo || v > hi) return false;
  *value = static_cast<int>(v);
  return true;
}

bool ParseSize(const std::string& text, int min, int max, int* width, int* height) {
  const size_t x = text.find_first_of("xX");
  int w = 0, h = 0;
  if (x == std::string::npos || !ParseInteger(text.substr(0, x), min, max, &w) ||
      !ParseInteger(text.substr(x + 1), min, max, &h)) {
    return false;
  }
  *width = w;
  *height = h;
  return true;
}

bool NumberOption(const Args& args, const std::string& option, float lo, float hi, float* value,
                  const char* program) {
  if (!args.Has(option) || ParseNumber(args.Get(option), lo, hi, value)) return true;
  std::fprintf(stderr, "%s: %s takes a number from %s to %s, not '%s'\n", program, option.c_str(),
               Bound(lo).c_str(), Bound(hi).c_str(), args.Get(option).c_str());
  return false;
}

bool IntegerOption(const Args& args, const std::string& option, int lo, int hi, int* value,
                   const char* program) {
  if (!args.Has(option) || ParseInteger(args.Get(option), lo, hi, value)) return true;
  std::fprintf(stderr, "%s: %s takes a whole number from %d to %d, not '%s'\n", program,
               option.c_str(), lo, hi, args.Get(option).c_str());
  return false;
}

bool SpeedOption(const Args& args, float* speed, const char* program) {
  return NumberOption(args, "--speed", kMinSpeed, kMaxSpeed, speed, program);
}

bool ViewOption(const Args& args, std::optional<gl::View>* view, const char* program) {
  if (!args.Has("--view")) return true;
  const std::optional<gl::View> v = gl::ParseView(args.Get("--view"));
  if (!v) {
    std::fprintf(stderr, "%s: --view must be viewer, signer, side or top, not '%s'\n", program,
                 args.Get("--view").c_str());
    return false;
  }
  *view = v;
  return true;
}

bool FramesOption(const Args& args, int* frames, const char* program) {
  return IntegerOption(args, "--frames", 1, 1000000, frames, program);
}

bool SizeOption(const Args& args, int min_width, int min_height, int* width, int* height,
                const char* program) {
  constexpr int kMaxSide = 8192;
  if (!args.Has("--size")) return true;
  int w = 0, h = 0;
  if (ParseSize(args.Get("--size"), std::min(min_width, min_height), kMaxSide, &w, &h) &&
      w >= min_width && h >= min_height) {
    *width = w;
    *height = h;
    return true;
  }
  std::fprintf(stderr, "%s: --size must be WIDTHxHEIGHT, from %dx%d to %dx%d, not '%s'\n", program,
               min_width, min_height, kMaxSide, kMaxSide, args.Get("--size").c_str());
  return false;
}

bool SamplesOption(const Args& args, int* samples, const char* program) {
  if (!args.Has("--samples")) return true;
  int n = -1;
  if (ParseInteger(args.Get("--samples"), 0, 16, &n) && (n & (n - 1)) == 0 && n != 1) {
    *samples = n;
    return true;
  }
  std::fprintf(stderr, "%s: --samples must be 0, 2, 4, 8 or 16, not '%s'\n", program,
               args.Get("--samples").c_str());
  return false;
}

bool FpsOption(const Args& args, int max, int* fps, const char* program) {
  return IntegerOption(args, "--fps", 1, max, fps, program);
}

bool HandMeshOptions(const Args& args, HandMeshChoice* choice, const char* program) {
  HandMeshChoice c;
  if (args.Has("--mesh")) {
    const std::string mesh = args.Get("--mesh");
    if (mesh != "skin" && mesh != "segments") {
      std::fprintf(stderr, "%s: --mesh must be skin or segments, not '%s'\n", program,
                   mesh.c_str());
      return false;
    }
    c.segments = mesh == "segments";
  }
  c.hand = args.Get("--hand");
  c.hand_map = args.Get("--hand-map");
  if (args.Has("--hand") && c.hand.empty()) {
    std::fprintf(stderr, "%s: --hand needs a glTF file\n", program);
    return false;
  }
  if (args.Has("--hand-map") && c.hand.empty()) {
    std::fprintf(stderr, "%s: --hand-map goes with --hand FILE.glb\n", program);
    return false;
  }
  if (c.segments && !c.hand.empty()) {
    std::fprintf(stderr, "%s: --hand draws a skinned hand; it cannot go with --mesh segments\n",
                 program);
    return false;
  }
  *choice = c;
  return true;
}

}  // namespace dactyl::app
