// SPDX-License-Identifier: MIT
#include "dactyl/io/gesture_io.h"

#include <tinyxml2.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "dactyl/io/file_util.h"
#include "io/number_format.h"
#include "io/xml_util.h"

namespace dactyl {
namespace {

using tinyxml2::XMLElement;

// Reads the 21 DOF elements of one <phase>; `number` is 1-based. A value
// outside its DOF's limits is an error, read as the nearest limit and
// counted in `clamped`; true when no other error was found.
bool ParsePhase(const XMLElement& element, int number, const std::string& path, Phase* phase,
                Problems* problems, int* clamped) {
  const std::string context = "phase " + std::to_string(number) + ": ";
  const int errors_before = problems->ErrorCount();
  const int clamped_before = *clamped;
  std::array<bool, kDofCount> seen{};
  int last = -1;
  for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a; a = a->Next()) {
    problems->AddError(path, element.GetLineNum(),
                       context + "unexpected attribute '" + a->Name() + "'");
  }
  internal::CheckNoStrayText(element, path, context, problems);
  for (const XMLElement* e = element.FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    const int line = e->GetLineNum();
    const std::optional<int> dof = FindDof(e->Name());
    if (!dof) {
      problems->AddError(path, line, context + "unknown element <" + std::string(e->Name()) + ">");
      continue;
    }
    const std::string name(GetDofInfo(*dof).name);
    if (seen[*dof]) {
      problems->AddError(path, line, context + "repeated <" + name + ">");
      continue;
    }
    seen[*dof] = true;
    if (*dof < last) {
      problems->AddError(path, line,
                         context + "<" + name + "> comes after <" +
                             std::string(GetDofInfo(last).name) +
                             ">; the DOFs must follow the DTD's order");
    }
    last = std::max(last, *dof);
    if (e->FirstChildElement() != nullptr) {
      problems->AddError(path, line, context + "<" + name + "> must hold only a number");
      continue;
    }
    const char* text = e->GetText();
    float value = 0;
    if (text == nullptr) {
      problems->AddError(path, line, context + "<" + name + "> is empty");
      continue;
    }
    const DofInfo& info = GetDofInfo(*dof);
    bool out_of_range = false;
    const std::string shown =
        std::string(text).substr(0, 40) + (std::strlen(text) > 40 ? "..." : "");
    if (!internal::ParseFloat(text, &value, &out_of_range)) {
      if (!out_of_range) {
        problems->AddError(path, line, context + "<" + name + ">: not a number: '" + shown + "'");
        continue;
      }
      // A well-formed number too large (or too small) for a float.
      const double d = std::strtod(text, nullptr);
      value = d > FLT_MAX ? HUGE_VALF : d < -FLT_MAX ? -HUGE_VALF : static_cast<float>(d);
    }
    if (!(value >= info.min && value <= info.max)) {
      const float limit = value < info.min ? info.min : info.max;
      problems->AddError(
          path, line,
          context + "value " + (out_of_range ? "'" + shown + "'" : internal::FormatFloat(value)) +
              " out of range for " + name + " (" + internal::FormatFloat(info.min) + ".." +
              internal::FormatFloat(info.max) + "); read as " + internal::FormatFloat(limit));
      value = limit;
      ++*clamped;
    }
    (*phase)[*dof] = value;
  }
  for (int i = 0; i < kDofCount; ++i) {
    if (!seen[i]) {
      problems->AddError(path, element.GetLineNum(),
                         context + "missing <" + std::string(GetDofInfo(i).name) + ">");
    }
  }
  return problems->ErrorCount() - errors_before == *clamped - clamped_before;
}

}  // namespace

Result<Gesture> ParseGesture(std::string_view xml, const std::string& path) {
  Result<Gesture> result;
  tinyxml2::XMLDocument doc;
  const XMLElement* root = internal::ParseXmlRoot(doc, xml, path, "gesture", &result.problems);
  if (root == nullptr) return result;
  for (const tinyxml2::XMLAttribute* a = root->FirstAttribute(); a; a = a->Next()) {
    result.problems.AddError(path, root->GetLineNum(),
                             std::string("unexpected attribute '") + a->Name() +
                                 "' on <gesture> (metadata belongs in the "
                                 "alphabet manifest)");
  }
  internal::CheckNoStrayText(*root, path, "", &result.problems);
  Gesture gesture;
  int number = 0;
  int clamped = 0;  // Values read as their limit: errors that still give a gesture.
  for (const XMLElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "phase") {
      result.problems.AddError(
          path, e->GetLineNum(),
          std::string("unexpected <") + e->Name() + "> in <gesture>; expected <phase>");
      continue;
    }
    if (number == kMaxPhasesPerGesture) {
      result.problems.AddError(
          path, e->GetLineNum(),
          "too many phases: a gesture may have at most " + std::to_string(kMaxPhasesPerGesture));
      break;
    }
    Phase phase;
    if (ParsePhase(*e, ++number, path, &phase, &result.problems, &clamped)) {
      gesture.phases.push_back(phase);
    }
  }
  if (number < kMinPhasesPerGesture) {
    result.problems.AddError(path, root->GetLineNum(),
                             "a gesture needs at least 2 phases (a hold and a release), found " +
                                 std::to_string(number));
  }
  if (result.problems.ErrorCount() == clamped) result.value = std::move(gesture);
  return result;
}

Result<Gesture> LoadGesture(const std::string& path) {
  std::string text;
  Result<Gesture> result;
  if (!ReadFile(path, &text, &result.problems, kMaxGestureFileBytes)) return result;
  return ParseGesture(text, path);
}

std::string FormatGesture(const Gesture& gesture) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<gesture>\n";
  for (const Phase& phase : gesture.phases) {
    out += "  <phase>\n";
    for (int i = 0; i < kDofCount; ++i) {
      const std::string name(GetDofInfo(i).name);
      out += "    <" + name + ">" + internal::FormatFloat(phase[i]) + "</" + name + ">\n";
    }
    out += "  </phase>\n";
  }
  out += "</gesture>\n";
  return out;
}

Problems SaveGesture(const std::string& path, const Gesture& gesture, bool* written) {
  return WriteFileIfChanged(path, FormatGesture(gesture), written);
}

}  // namespace dactyl
