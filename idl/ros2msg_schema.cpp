// The ros2msg text of a type (MCAP's ros2 profile: what rosbag2 writes and Foxglove reads), made
// from the type's IDL text: our IDL files are a small, regular subset (modules, @final structs,
// X_Constants modules of consts, sequences, arrays, strings), and this reads only that subset.
#include <cctype>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "idl_schema.hpp"

namespace gpmppi::msgs {

namespace {

std::vector<std::string> tokens_of(std::string_view text) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
               c == ':' || c == '@') {
      std::size_t j = i;
      while (j < text.size() &&
             (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' ||
              text[j] == '-' || text[j] == '.' || text[j] == ':' || text[j] == '@')) {
        ++j;
      }
      out.emplace_back(text.substr(i, j - i));
      i = j;
    } else {
      out.emplace_back(1, c);
      ++i;
    }
  }
  return out;
}

// "pkg::msg::Name" -> "pkg/Name"; a primitive -> its .msg name.
std::string msg_type(const std::string& idl) {
  static const std::map<std::string, std::string> primitives{
      {"boolean", "bool"},   {"octet", "byte"},    {"char", "char"},      {"int8", "int8"},
      {"uint8", "uint8"},    {"int16", "int16"},   {"uint16", "uint16"},  {"int32", "int32"},
      {"uint32", "uint32"},  {"int64", "int64"},   {"uint64", "uint64"},  {"float", "float32"},
      {"double", "float64"}, {"string", "string"}, {"wstring", "wstring"}};
  if (auto it = primitives.find(idl); it != primitives.end()) return it->second;
  const auto first = idl.find("::");
  const auto last = idl.rfind("::");
  if (first == std::string::npos) throw std::invalid_argument("unscoped IDL type " + idl);
  return idl.substr(0, first) + "/" + idl.substr(last + 2);
}

struct Struct {
  std::vector<std::string> lines;  // .msg lines: constants, then fields
  std::vector<std::string> uses;   // the "pkg::msg::Name" types of its fields, in order
};

class Parser {
 public:
  explicit Parser(std::string_view text) : t_(tokens_of(text)) {}

  std::map<std::string, Struct> parse() {
    std::vector<std::string> scope;
    while (i_ < t_.size()) {
      const std::string& w = t_[i_];
      if (w == "module") {
        scope.push_back(t_[i_ + 1]);
        expect(i_ + 2, "{");
        i_ += 3;
      } else if (w == "}") {
        scope.pop_back();
        i_ += 2;  // "};"
      } else if (w == "const") {
        const_(scope);
      } else if (w.rfind("@", 0) == 0) {
        ++i_;
      } else if (w == "struct") {
        struct_(scope);
      } else {
        throw std::invalid_argument("IDL: unexpected '" + w + "'");
      }
    }
    return std::move(structs_);
  }

 private:
  void expect(std::size_t at, const char* what) const {
    if (at >= t_.size() || t_[at] != what) {
      throw std::invalid_argument(std::string("IDL: expected '") + what + "'");
    }
  }
  static std::string joined(const std::vector<std::string>& scope, std::size_t n) {
    std::string s;
    for (std::size_t k = 0; k < n; ++k) s += (k ? "::" : "") + scope[k];
    return s;
  }
  // const T NAME = VALUE; inside module Name_Constants: a constant of struct Name.
  void const_(const std::vector<std::string>& scope) {
    const std::string type = msg_type(t_[i_ + 1]);
    const std::string name = t_[i_ + 2];
    expect(i_ + 3, "=");
    std::string value;
    for (i_ += 4; t_[i_] != ";"; ++i_) value += t_[i_];
    ++i_;
    std::string owner = scope.back();
    const std::string suffix = "_Constants";
    if (owner.size() > suffix.size() && owner.ends_with(suffix)) {
      owner.resize(owner.size() - suffix.size());
    }
    const std::string full = joined(scope, scope.size() - 1) + "::" + owner;
    structs_[full].lines.push_back(type + " " + name + "=" + value);
  }
  // The type at i_: sequence<T[, N]>, string[<N>], or a name; returns its .msg spelling.
  std::string type_(std::vector<std::string>& uses) {
    if (t_[i_] == "sequence") {
      expect(i_ + 1, "<");
      i_ += 2;
      std::string element = type_(uses);
      std::string bound;
      if (t_[i_] == ",") {
        bound = t_[i_ + 1];
        i_ += 2;
      }
      expect(i_, ">");
      ++i_;
      return element + (bound.empty() ? "[]" : "[<=" + bound + "]");
    }
    const std::string idl = t_[i_++];
    if ((idl == "string" || idl == "wstring") && t_[i_] == "<") {
      const std::string bound = t_[i_ + 1];
      i_ += 3;
      return msg_type(idl) + "<=" + bound;
    }
    if (idl.find("::") != std::string::npos) uses.push_back(idl);
    return msg_type(idl);
  }
  void struct_(const std::vector<std::string>& scope) {
    const std::string full = joined(scope, scope.size()) + "::" + t_[i_ + 1];
    expect(i_ + 2, "{");
    i_ += 3;
    Struct& s = structs_[full];
    while (t_[i_] != "}") {
      std::string type = type_(s.uses);
      const std::string name = t_[i_++];
      if (t_[i_] == "[") {
        type += "[" + t_[i_ + 1] + "]";
        i_ += 3;
      }
      expect(i_, ";");
      ++i_;
      s.lines.push_back(type + " " + name);
    }
    i_ += 2;  // "};"
  }

  std::vector<std::string> t_;
  std::size_t i_ = 0;
  std::map<std::string, Struct> structs_;
};

void append(const std::string& type, const std::map<std::string, Struct>& structs, bool root,
            std::vector<std::string>& done, std::string& out) {
  for (const auto& d : done) {
    if (d == type) return;
  }
  done.push_back(type);
  const auto it = structs.find(type);
  if (it == structs.end()) throw std::invalid_argument("IDL: no struct " + type);
  if (!root) {
    out += std::string(80, '=') + "\nMSG: " + msg_type(type) + "\n";
  }
  for (const auto& line : it->second.lines) out += line + "\n";
  for (const auto& dep : it->second.uses) append(dep, structs, false, done, out);
}

}  // namespace

std::string ros2msg_schema(std::string_view type_name) {
  const std::string_view idl = idl_schema(type_name);
  if (idl.empty()) return {};
  const auto structs = Parser(idl).parse();
  std::vector<std::string> done;
  std::string out;
  append(std::string(type_name), structs, true, done, out);
  return out;
}

}  // namespace gpmppi::msgs
