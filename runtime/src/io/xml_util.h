// SPDX-License-Identifier: MIT
// tinyxml2 helpers shared by the XML loaders.
#ifndef DACTYL_SRC_IO_XML_UTIL_H_
#define DACTYL_SRC_IO_XML_UTIL_H_

#include <tinyxml2.h>

#include <string>
#include <string_view>

#include "dactyl/problem.h"

namespace dactyl::internal {

// Parses `xml` into `doc` and checks that the root element is `root_name`.
// Returns the root, or null after adding an error naming the line.
const tinyxml2::XMLElement* ParseXmlRoot(tinyxml2::XMLDocument& doc, std::string_view xml,
                                         const std::string& path, const char* root_name,
                                         Problems* problems);

// Adds an error for every child of `element` that is neither an element nor
// white-space text nor a comment. `context` starts the message.
void CheckNoStrayText(const tinyxml2::XMLElement& element, const std::string& path,
                      const std::string& context, Problems* problems);

// The XML-escaped form of `text`, for attribute values.
std::string EscapeXml(std::string_view text);

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_IO_XML_UTIL_H_
