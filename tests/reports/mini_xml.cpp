#include "mini_xml.h"

#include <cctype>
#include <stdexcept>

namespace lblcheck::reports::test {
namespace {

struct Parser {
  std::string_view s;
  std::size_t i = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(what + " at offset " + std::to_string(i));
  }
  bool starts(std::string_view p) const { return s.substr(i, p.size()) == p; }
  void expect(std::string_view p) {
    if (!starts(p)) fail("expected '" + std::string(p) + "'");
    i += p.size();
  }
  void skip_space() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  std::string name() {
    const std::size_t from = i;
    while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '-' ||
                            s[i] == '_' || s[i] == ':' || s[i] == '.'))
      ++i;
    if (i == from) fail("expected a name");
    return std::string(s.substr(from, i - from));
  }
  // Character data up to `stop`, with references resolved; raw '<' or '&'
  // outside a reference is an error, as in XML.
  std::string chars(char stop) {
    std::string out;
    while (i < s.size() && s[i] != stop) {
      const char c = s[i];
      if (c == '<') fail("raw '<' in character data");
      if (c == '&') {
        const std::size_t semi = s.find(';', i);
        if (semi == std::string_view::npos) fail("unterminated reference");
        const std::string_view ref = s.substr(i + 1, semi - i - 1);
        if (ref == "amp")
          out += '&';
        else if (ref == "lt")
          out += '<';
        else if (ref == "gt")
          out += '>';
        else if (ref == "quot")
          out += '"';
        else if (ref == "apos")
          out += '\'';
        else if (ref.size() > 1 && ref[0] == '#') {
          const unsigned long cp = ref[1] == 'x'
                                       ? std::stoul(std::string(ref.substr(2)), nullptr, 16)
                                       : std::stoul(std::string(ref.substr(1)));
          if (cp >= 0x80) fail("non-ASCII numeric reference not supported by this checker");
          out += static_cast<char>(cp);
        } else {
          fail("unknown entity &" + std::string(ref) + ";");
        }
        i = semi + 1;
        continue;
      }
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') fail("control character");
      out += c;
      ++i;
    }
    return out;
  }
  XmlElement element() {
    expect("<");
    XmlElement e;
    e.name = name();
    while (true) {
      skip_space();
      if (starts("/>")) {
        i += 2;
        return e;
      }
      if (starts(">")) {
        ++i;
        break;
      }
      const std::string key = name();
      skip_space();
      expect("=");
      skip_space();
      const char quote = i < s.size() ? s[i] : '\0';
      if (quote != '"' && quote != '\'') fail("unquoted attribute");
      ++i;
      const std::string value = chars(quote);
      expect(std::string(1, quote));
      if (!e.attributes.emplace(key, value).second) fail("duplicate attribute " + key);
    }
    while (true) {
      if (i >= s.size()) fail("unclosed element " + e.name);
      if (starts("</")) {
        i += 2;
        if (name() != e.name) fail("mismatched end tag for " + e.name);
        skip_space();
        expect(">");
        return e;
      }
      if (starts("<")) {
        e.children.push_back(element());
      } else {
        e.text += chars('<');
      }
    }
  }
};

}  // namespace

std::vector<const XmlElement*> XmlElement::all(std::string_view element_name) const {
  std::vector<const XmlElement*> out;
  for (const auto& c : children) {
    if (c.name == element_name) out.push_back(&c);
    const auto deeper = c.all(element_name);
    out.insert(out.end(), deeper.begin(), deeper.end());
  }
  return out;
}

std::string XmlElement::attr(const std::string& key) const {
  const auto it = attributes.find(key);
  return it == attributes.end() ? std::string() : it->second;
}

std::optional<XmlElement> parse_xml(std::string_view doc, std::string* error) {
  try {
    Parser p{doc};
    if (p.starts("<?xml")) {
      const std::size_t end = doc.find("?>");
      if (end == std::string_view::npos) p.fail("unterminated prolog");
      p.i = end + 2;
    }
    p.skip_space();
    XmlElement root = p.element();
    p.skip_space();
    if (p.i != doc.size()) p.fail("content after the root element");
    return root;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return std::nullopt;
  }
}

}  // namespace lblcheck::reports::test
