#pragma once
// Structure checks of the lesson HTML, written independently of the renderer: tags balanced
// and properly nested, only the rich-text subset QTextDocument shows, no TeX left.

#include <string>
#include <vector>

namespace lesson_test {

/// "" when every tag is one of the allowed ones and opening and closing tags nest properly;
/// else what is wrong.
inline std::string htmlProblem(const std::string& html) {
  static const std::vector<std::string> allowed = {"p", "h3", "ul", "ol", "li", "b", "i", "code", "table", "tr",
                                                   "td", "th", "sub", "sup", "span", "blockquote", "br"};
  std::vector<std::string> open;
  for (std::size_t i = 0; i < html.size(); ++i) {
    if (html[i] == '>') return "a raw '>' at " + std::to_string(i);
    if (html[i] != '<') continue;
    const std::size_t end = html.find('>', i);
    if (end == std::string::npos) return "an unclosed '<' at " + std::to_string(i);
    std::string tag = html.substr(i + 1, end - i - 1);
    const bool closing = !tag.empty() && tag[0] == '/';
    if (closing) tag.erase(0, 1);
    const std::string name = tag.substr(0, tag.find(' '));
    bool known = false;
    for (const auto& a : allowed) known = known || a == name;
    if (!known) return "the tag <" + tag + ">";
    if (name != "br") {
      if (!closing) {
        open.push_back(name);
      } else {
        if (open.empty() || open.back() != name) return "</" + name + "> closes <" + (open.empty() ? "" : open.back()) + ">";
        open.pop_back();
      }
    }
    i = end;
  }
  if (!open.empty()) return "<" + open.back() + "> is not closed";
  // Entities only: every '&' starts &name; or &#digits;.
  for (std::size_t i = html.find('&'); i != std::string::npos; i = html.find('&', i + 1)) {
    const std::size_t semi = html.find(';', i);
    if (semi == std::string::npos || semi - i > 8) return "a raw '&' at " + std::to_string(i);
  }
  return {};
}

/// True when a TeX command (a backslash before a letter) or a `$` is left in the HTML.
inline bool hasRawTex(const std::string& html) {
  for (std::size_t i = 0; i + 1 < html.size(); ++i)
    if (html[i] == '\\' && ((html[i + 1] >= 'a' && html[i + 1] <= 'z') || (html[i + 1] >= 'A' && html[i + 1] <= 'Z')))
      return true;
  return html.find('$') != std::string::npos;
}

}  // namespace lesson_test
