#pragma once
// Text for XML and HTML documents (the KML export, the mission page): & < > " ' written as character
// references, so that a scenario's names cannot end an element or an attribute. The apostrophe is &#39;,
// which both XML and HTML read (HTML 4 has no &apos;).

#include <string>
#include <string_view>

namespace rescueplan {

inline std::string escape_markup(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace rescueplan
