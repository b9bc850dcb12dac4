#include "runtime/xml_reader.hpp"

#include "runtime/fixed_text.hpp"

#include <libxml/parser.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

namespace gondola {

std::string read_text_file(const std::string& path, const char* what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw DeploymentError(Where{path, 0, ""}, std::string("is a directory; expected the ") + what + " file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DeploymentError(Where{path, 0, ""}, std::string("cannot read the ") + what + " file (does it exist?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

XmlDocument::XmlDocument(const std::string& text, const std::string& file_name) {
  // The first error says what went wrong; later ones are often its echo ("Premature end of data").
  struct FirstError {
    int line = 0;
    std::string message;
  } first;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw DeploymentError(Where{file_name, 0, ""}, "the file is empty; expected an XML document");
  xmlSetStructuredErrorFunc(&first, [](void* ctx, XmlErrorPtr e) {
    auto* f = static_cast<FirstError*>(ctx);
    if (f->message.empty() && e && e->message) *f = FirstError{e->line, e->message};
  });
  doc_ = xmlReadMemory(text.data(), static_cast<int>(text.size()), file_name.c_str(), nullptr,
                       XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  if (!doc_) {
    std::string msg = first.message.empty() ? "unreadable XML" : first.message;
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    throw DeploymentError(Where{file_name, first.line, ""}, "malformed XML: " + msg);
  }
  if (!xmlDocGetRootElement(doc_)) {
    xmlFreeDoc(doc_);
    throw DeploymentError(Where{file_name, 0, ""}, "the file has no root element");
  }
}

XmlDocument::~XmlDocument() { xmlFreeDoc(doc_); }

xmlNode* XmlDocument::root() const { return xmlDocGetRootElement(doc_); }

bool is_element(xmlNode* n, const char* name) {
  return n && n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

std::string text_content(xmlNode* n) {
  xmlChar* c = xmlNodeGetContent(n);
  std::string s = c ? reinterpret_cast<const char*>(c) : "";
  xmlFree(c);
  const auto b = s.find_first_not_of(" \t\r\n");
  const auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

Where XmlReader::where(xmlNode* node) const {
  return Where{file_, static_cast<int>(xmlGetLineNo(node)), reinterpret_cast<const char*>(node->name)};
}

void XmlReader::throw_if_problems() {
  if (!problems_.empty()) throw DeploymentError(std::move(problems_));
}

std::optional<std::string> XmlReader::attr(xmlNode* node, const char* name) const {
  xmlChar* v = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

std::string XmlReader::required(xmlNode* node, const char* name, const char* example) {
  auto v = attr(node, name);
  if (!v || v->empty()) {
    problem(node, std::string("missing attribute '") + name + "' (e.g. " + name + "=\"" + example + "\")");
    return {};
  }
  return *v;
}

void XmlReader::allowed_attributes(xmlNode* node, std::initializer_list<const char*> names) {
  for (xmlAttr* a = node->properties; a; a = a->next) {
    const std::string n(reinterpret_cast<const char*>(a->name));
    bool ok = false;
    for (const char* allowed : names) ok = ok || n == allowed;
    if (!ok) {
      std::string list;
      std::vector<std::string_view> candidates;
      for (const char* allowed : names) {
        list += std::string(list.empty() ? "" : ", ") + allowed;
        candidates.emplace_back(allowed);
      }
      const std::string_view hint = nearest_name(n, candidates);
      // Worded as the schema's errors are (runtime/deployment_schema.cpp).
      problem(node, "unknown attribute '" + n + "'" +
                        (hint.empty() ? "; allowed here: " : "; did you mean '" + std::string(hint) + "'? allowed here: ") +
                        list);
    }
  }
}

std::optional<long> XmlReader::integer(xmlNode* node, const char* name, long lo, long hi) {
  auto v = attr(node, name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  const long x = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || x < lo || x > hi) {
    problem(node, std::string("attribute ") + name + "=\"" + *v + "\" must be a whole number in " + std::to_string(lo) +
                      ".." + std::to_string(hi));
    return std::nullopt;
  }
  return x;
}

std::optional<double> XmlReader::number(xmlNode* node, const char* name, double lo, double hi, const char* unit) {
  auto v = attr(node, name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(x) || x < lo || x > hi) {
    std::ostringstream msg;
    msg << "attribute " << name << "=\"" << *v << "\" must be a finite number in " << lo << ".." << hi << " " << unit;
    problem(node, msg.str());
    return std::nullopt;
  }
  return x;
}

void XmlReader::unexpected_child(xmlNode* child, const char* parent, const char* expected) {
  problem(child, std::string("unexpected element inside <") + parent + ">; expected " + expected);
}

}  // namespace gondola
