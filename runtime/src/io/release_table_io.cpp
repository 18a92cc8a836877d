// SPDX-License-Identifier: MIT
#include "dactyl/io/release_table_io.h"

#include <tinyxml2.h>

#include <map>

#include "dactyl/io/file_util.h"
#include "io/release_table_entries.h"
#include "io/xml_util.h"

namespace dactyl {
namespace internal {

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
    if (name != "skip" && name != "release") {
      problems->AddError(path, line,
                         "unexpected <" + name +
                             "> in <release-table>; expected <skip> or "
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
      if (attribute != "from" && attribute != "to") {
        problems->AddWarning(path, line, "unknown attribute '" + attribute + "' ignored");
      }
    }
    ReleaseEntry entry{from, to, name == "skip", line};
    const auto key = std::make_pair(entry.from, entry.to);
    const auto it = seen.find(key);
    if (it != seen.end()) {
      const std::string where = "line " + std::to_string(it->second.line);
      if (it->second.skip != entry.skip) {
        problems->AddError(path, line,
                           "pair " + entry.from + " -> " + entry.to +
                               " is both skipped and released (see " + where + ")");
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

}  // namespace internal

Result<ReleaseTable> ParseReleaseTable(std::string_view xml, const std::string& path) {
  Result<ReleaseTable> result;
  std::vector<internal::ReleaseEntry> entries;
  if (!internal::ParseReleaseEntries(xml, path, &entries, &result.problems)) {
    return result;
  }
  ReleaseTable table;
  for (const internal::ReleaseEntry& e : entries) {
    if (e.skip) table.SetSkipped(e.from, e.to, true);
  }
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
  for (const auto& [from, to] : table.skipped_pairs()) {
    out += "  <skip from=\"" + internal::EscapeXml(from) + "\" to=\"" + internal::EscapeXml(to) +
           "\"/>\n";
  }
  out += "</release-table>\n";
  return out;
}

Problems SaveReleaseTable(const std::string& path, const ReleaseTable& table, bool* written) {
  return WriteFileIfChanged(path, FormatReleaseTable(table), written);
}

}  // namespace dactyl
