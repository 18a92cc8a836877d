// SPDX-License-Identifier: MIT
// Reference images: the photos an author puts beside or behind the hand
// while shaping a letter in the editor, kept apart from the gestures in the
// alphabet folder's sidecar file references.json (docs/file-formats.md,
// "Reference images"). The gesture files never mention them; nothing but
// the editor reads them.
//
// Reading checks every value and goes on past a bad entry: a value of the
// wrong type drops that entry (with an error), a number out of range is
// taken as the nearest allowed one (with a warning). Whether each image is
// there and is a PNG or JPEG is checked apart (CheckReferenceImageFile), on
// the document as it is.
#ifndef DACTYL_IO_REFERENCE_IMAGES_IO_H_
#define DACTYL_IO_REFERENCE_IMAGES_IO_H_

#include <string>
#include <string_view>
#include <vector>

#include "dactyl/io/file_util.h"
#include "dactyl/problem.h"

namespace dactyl {

inline constexpr const char* kReferencesFileName = "references.json";
// Far above any real alphabet's sidecar (a line or two a letter).
inline constexpr size_t kMaxReferencesBytes = 1u << 20;

// Where the image goes in the viewport: behind the hand, filling the view,
// or in its own area beside the hand (the hand in the left half).
enum class ReferencePlacement { kBehind, kBeside };
std::string_view ReferencePlacementName(ReferencePlacement p);  // "behind" / "beside"

// The allowed ranges; the editor's fields and the reader keep values
// inside them, so a saved file always reads back.
inline constexpr float kMinReferenceScale = 0.1f, kMaxReferenceScale = 10.f;
inline constexpr float kMaxReferenceOffset = 1.f;

// One letter's reference image and how it is shown.
struct ReferenceImage {
  // The image file: relative to the alphabet folder ('/' separated), or
  // absolute. Never empty in a valid reference.
  std::string image;
  ReferencePlacement placement = ReferencePlacement::kBehind;
  float opacity = 0.5f;  // 0 (invisible) to 1 (opaque).
  // Times the size that fits the image whole into its area (aspect kept),
  // kMinReferenceScale to kMaxReferenceScale.
  float scale = 1;
  // The image's centre moved from its area's centre, in fractions of the
  // area's width (x, to the right) and height (y, up): -1 to 1.
  float offset_x = 0, offset_y = 0;

  // Every number brought into its range (NaN to the default).
  void Clamp();
  bool operator==(const ReferenceImage& o) const;
  bool operator!=(const ReferenceImage& o) const { return !(*this == o); }
};

// A letter's reference, named by the letter (as in the manifest).
struct LetterReference {
  std::string letter;
  ReferenceImage reference;
  bool operator==(const LetterReference& o) const {
    return letter == o.letter && reference == o.reference;
  }
};
// The sidecar's content, in the file's order (each letter once).
using ReferenceImages = std::vector<LetterReference>;

// Parses the sidecar's JSON; problems name `path` and the line.
Result<ReferenceImages> ParseReferenceImages(std::string_view json, const std::string& path);
std::string FormatReferenceImages(const ReferenceImages& references);

// Reads `dir`/references.json. A missing file is no problem (an empty
// list); one that cannot be read or parsed has no value, with errors.
// `stamp`, when given, receives the stamp of the bytes parsed.
Result<ReferenceImages> LoadReferenceImages(const std::string& dir, FileStamp* stamp = nullptr);

// `image` resolved against the alphabet folder `dir` (an absolute path
// stays as it is).
std::string ReferenceImagePath(const std::string& dir, const std::string& image);

// Why the reference image `image` of the alphabet folder `dir` cannot be
// shown: missing, not a regular file, or not a PNG or JPEG image by its
// first bytes. "" when it looks right (decoding may still fail).
std::string ReferenceImageFileProblem(const std::string& dir, const std::string& image);

// `path` (absolute, or relative to the current folder) as a reference's
// image: relative to `dir` when both are on the same root, else absolute.
std::string ReferenceImageRelativePath(const std::string& dir, const std::string& path);

}  // namespace dactyl

#endif  // DACTYL_IO_REFERENCE_IMAGES_IO_H_
