// SPDX-License-Identifier: MIT
#include "io/xml_util.h"

#include <algorithm>

namespace dactyl::internal {
namespace {

const char* Describe(tinyxml2::XMLError error) {
  switch (error) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      return "empty document";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      return "element not closed, or closed by another tag";
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      return "malformed element";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      return "malformed attribute";
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      return "malformed text";
    case tinyxml2::XML_ERROR_PARSING_CDATA:
      return "malformed CDATA section";
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
      return "malformed comment";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
      return "malformed declaration";
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN:
      return "malformed markup";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
      return "elements nested too deeply";
    default:
      return "XML syntax error";
  }
}

bool IsBlank(const char* text) {
  for (; *text != '\0'; ++text) {
    if (*text != ' ' && *text != '\t' && *text != '\n' && *text != '\r') {
      return false;
    }
  }
  return true;
}

}  // namespace

const tinyxml2::XMLElement* ParseXmlRoot(tinyxml2::XMLDocument& doc, std::string_view xml,
                                         const std::string& path, const char* root_name,
                                         Problems* problems) {
  const tinyxml2::XMLError error = doc.Parse(xml.data(), xml.size());
  if (error != tinyxml2::XML_SUCCESS) {
    problems->AddError(path, doc.ErrorLineNum(),
                       std::string("not well-formed XML: ") + Describe(error));
    return nullptr;
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) {
    problems->AddError(path, 1, std::string("no <") + root_name + "> element");
    return nullptr;
  }
  if (std::string_view(root->Name()) != root_name) {
    problems->AddError(
        path, root->GetLineNum(),
        std::string("root element is <") + root->Name() + ">, expected <" + root_name + ">");
    return nullptr;
  }
  return root;
}

void CheckNoStrayText(const tinyxml2::XMLElement& element, const std::string& path,
                      const std::string& context, Problems* problems) {
  for (const tinyxml2::XMLNode* node = element.FirstChild(); node != nullptr;
       node = node->NextSibling()) {
    if (const tinyxml2::XMLText* text = node->ToText()) {
      if (!IsBlank(text->Value())) {
        std::string shown = text->Value();
        const size_t first = shown.find_first_not_of(" \t\r\n");
        const size_t last = shown.find_last_not_of(" \t\r\n");
        shown = shown.substr(first, std::min<size_t>(last - first + 1, 40));
        problems->AddError(path, node->GetLineNum(), context + "unexpected text '" + shown + "'");
      }
    }
  }
}

std::string EscapeXml(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace dactyl::internal
