// SPDX-License-Identifier: MIT
#include "dactyl/io/release_table_io.h"

#include <tinyxml2.h>

#include <map>

#include "dactyl/io/file_util.h"
#include "io/number_format.h"
#include "io/release_table_entries.h"
#include "io/xml_util.h"

namespace dactyl {
namespace internal {
namespace {

// The attributes each element may have.
bool KnownAttribute(const std::string& element, const std::string& attribute) {
  if (attribute == "from" || attribute == "to") return true;
  return element == "partial" && (attribute == "chains" || attribute == "via" ||
                                  attribute == "at" || attribute == "stagger");
}

// "skipped", "released", "partial": what an entry makes its pair.
std::string EntryWord(TransitionKind kind) {
  switch (kind) {
    case TransitionKind::kDirect:
      return "skipped";
    case TransitionKind::kRelease:
      return "released";
    case TransitionKind::kPartial:
      return "partial";
  }
  return "";
}

// A number attribute in [min, max]; `fallback` when it is absent.
bool ReadFraction(const tinyxml2::XMLElement& e, const char* name, float min, float max,
                  float fallback, float* value, std::string* error) {
  const char* text = e.Attribute(name);
  if (text == nullptr) {
    *value = fallback;
    return true;
  }
  float parsed = 0;
  if (!ParseFloat(text, &parsed) || parsed < min || parsed > max) {
    *error = std::string("'") + name + "' must be a number from " + FormatFloat(min) + " to " +
             FormatFloat(max) + ", not '" + std::string(text).substr(0, 32) + "'";
    return false;
  }
  *value = parsed;
  return true;
}

// The partial release of a <partial> element, or false and why not.
bool ReadPartial(const tinyxml2::XMLElement& e, PartialRelease* partial, std::string* error) {
  const char* chains = e.Attribute("chains");
  if (chains == nullptr) {
    *error = "needs a 'chains' attribute (thumb, index, middle, ring, pinky)";
    return false;
  }
  partial->chains = 0;
  std::string_view rest = chains;
  while (!rest.empty()) {
    const size_t start = rest.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos) break;
    rest.remove_prefix(start);
    const size_t end = std::min(rest.find_first_of(" \t\r\n"), rest.size());
    const std::string_view name = rest.substr(0, end);
    rest.remove_prefix(end);
    const std::optional<Chain> chain = FindChain(name);
    if (!chain) {
      *error = "unknown chain '" + std::string(name.substr(0, 32)) +
               "' (thumb, index, middle, ring or pinky)";
      return false;
    }
    if ((partial->chains & ChainBit(*chain)) != 0) {
      *error = "chain '" + std::string(name) + "' is named twice";
      return false;
    }
    partial->chains |= ChainBit(*chain);
  }
  if (partial->chains == 0) {
    *error = "'chains' names no chain";
    return false;
  }
  if (!ReadFraction(e, "via", 0, 1, 1, &partial->via, error) ||
      !ReadFraction(e, "at", kMinViaAt, kMaxViaAt, 0.5f, &partial->at, error)) {
    return false;
  }
  partial->stagger = Stagger::kNone;
  if (const char* stagger = e.Attribute("stagger")) {
    const std::optional<Stagger> s = FindStagger(stagger);
    if (!s) {
      *error =
          "'stagger' must be none, late or early, not '" + std::string(stagger).substr(0, 32) + "'";
      return false;
    }
    partial->stagger = *s;
  }
  return true;
}

}  // namespace

bool ParseReleaseEntries(std::string_view xml, const std::string& path,
                         std::vector<ReleaseEntry>* entries, Problems* problems) {
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* root = ParseXmlRoot(doc, xml, path, "release-table", problems);
  if (root == nullptr) return false;
  CheckNoStrayText(*root, path, "", problems);
  std::map<std::pair<std::string, std::string>, ReleaseEntry> seen;
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    const int line = e->GetLineNum();
    if (name != "skip" && name != "release" && name != "partial") {
      problems->AddError(path, line,
                         "unexpected <" + name +
                             "> in <release-table>; expected <skip>, <partial> or "
                             "<release>");
      continue;
    }
    const char* from = e->Attribute("from");
    const char* to = e->Attribute("to");
    if (from == nullptr || to == nullptr || *from == '\0' || *to == '\0') {
      problems->AddError(path, line,
                         "<" + name +
                             "> needs non-empty 'from' and 'to' "
                             "attributes");
      continue;
    }
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string attribute = a->Name();
      if (!KnownAttribute(name, attribute)) {
        problems->AddWarning(path, line, "unknown attribute '" + attribute + "' ignored");
      }
    }
    ReleaseEntry entry{from, to, TransitionKind::kRelease, {}, line};
    if (name == "skip") entry.kind = TransitionKind::kDirect;
    if (name == "partial") {
      std::string error;
      if (!ReadPartial(*e, &entry.partial, &error)) {
        problems->AddError(path, line,
                           "<partial> " + entry.from + " -> " + entry.to + ": " + error +
                               "; the pair plays the whole release");
        continue;
      }
      entry.kind = TransitionKind::kPartial;
    }
    const auto key = std::make_pair(entry.from, entry.to);
    const auto it = seen.find(key);
    if (it != seen.end()) {
      const std::string where = "line " + std::to_string(it->second.line);
      if (it->second.kind != entry.kind) {
        problems->AddError(path, line,
                           "pair " + entry.from + " -> " + entry.to + " is both " +
                               EntryWord(it->second.kind) + " and " + EntryWord(entry.kind) +
                               " (see " + where + ")");
      } else {
        problems->AddWarning(
            path, line,
            "pair " + entry.from + " -> " + entry.to + " is listed twice (see " + where + ")");
      }
      continue;
    }
    seen.emplace(key, entry);
    entries->push_back(entry);
  }
  return true;
}

// Puts entry `e` (its names as given) into `table`.
void ApplyReleaseEntry(const ReleaseEntry& e, const std::string& from, const std::string& to,
                       ReleaseTable* table) {
  switch (e.kind) {
    case TransitionKind::kDirect:
      table->SetSkipped(from, to, true);
      break;
    case TransitionKind::kPartial:
      table->SetPartial(from, to, e.partial);
      break;
    case TransitionKind::kRelease:
      break;
  }
}

}  // namespace internal

Result<ReleaseTable> ParseReleaseTable(std::string_view xml, const std::string& path) {
  Result<ReleaseTable> result;
  std::vector<internal::ReleaseEntry> entries;
  if (!internal::ParseReleaseEntries(xml, path, &entries, &result.problems)) {
    return result;
  }
  ReleaseTable table;
  for (const internal::ReleaseEntry& e : entries)
    internal::ApplyReleaseEntry(e, e.from, e.to, &table);
  result.value = std::move(table);
  return result;
}

Result<ReleaseTable> LoadReleaseTable(const std::string& path) {
  std::string text;
  Result<ReleaseTable> result;
  if (!ReadFile(path, &text, &result.problems)) return result;
  return ParseReleaseTable(text, path);
}

std::string FormatReleaseTable(const ReleaseTable& table) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- Pairs not listed play the release phase. -->\n"
      "<release-table>\n";
  // In pair order, the two kinds interleaved, as an author reads them.
  auto skip = table.skipped_pairs().begin();
  auto partial = table.partial_pairs().begin();
  const auto names = [](const ReleaseTable::Pair& p) {
    return "from=\"" + internal::EscapeXml(p.first) + "\" to=\"" + internal::EscapeXml(p.second) +
           "\"";
  };
  while (skip != table.skipped_pairs().end() || partial != table.partial_pairs().end()) {
    const bool take_skip = partial == table.partial_pairs().end() ||
                           (skip != table.skipped_pairs().end() && *skip < partial->first);
    if (take_skip) {
      out += "  <skip " + names(*skip) + "/>\n";
      ++skip;
      continue;
    }
    const PartialRelease& p = partial->second;
    out += "  <partial " + names(partial->first) + " chains=\"" + ChainListText(p.chains) +
           "\" via=\"" + internal::FormatFloat(p.via) + "\" at=\"" + internal::FormatFloat(p.at) +
           "\"";
    if (p.stagger != Stagger::kNone)
      out += " stagger=\"" + std::string(StaggerName(p.stagger)) + "\"";
    out += "/>\n";
    ++partial;
  }
  out += "</release-table>\n";
  return out;
}

Problems SaveReleaseTable(const std::string& path, const ReleaseTable& table, bool* written) {
  return WriteFileIfChanged(path, FormatReleaseTable(table), written);
}

}  // namespace dactyl
