// YAML text of a sweep's trees (src/sweep/yaml_text.hpp).
#include "yaml_text.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

#include <fmt/format.h>


namespace impnav::sweep_detail {
namespace {

// Emits a node keeping what YAML::Dump loses: a quoted scalar stays quoted (a quoted "3" must
// still be rejected as a string by the scenario parser), explicit tags stay.
void emit(YAML::Emitter& out, const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      out << YAML::BeginMap;
      for (auto it = n.begin(); it != n.end(); ++it) {
        out << YAML::Key;
        emit(out, it->first);
        out << YAML::Value;
        emit(out, it->second);
      }
      out << YAML::EndMap;
      return;
    case YAML::NodeType::Sequence:
      out << YAML::BeginSeq;
      for (auto it = n.begin(); it != n.end(); ++it) emit(out, *it);
      out << YAML::EndSeq;
      return;
    case YAML::NodeType::Scalar: {
      const std::string& tag = n.Tag();
      if (tag == "!") {
        out << YAML::DoubleQuoted << n.Scalar();
      } else if (tag.empty() || tag == "?") {
        out << n.Scalar();
      } else {
        out << YAML::VerbatimTag(tag) << n.Scalar();
      }
      return;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: break;
  }
  out << YAML::Null;
}

// A direct block-style writer for the trees a sweep builds (about ten times faster than
// YAML::Emitter, whose plain-scalar checks cost more than parsing the text again). Plain scalars
// of the SPEC are written as they were read: in block context they are valid as they stand.
// Anything it is not sure of makes it give up, and dumpYaml falls back to YAML::Emitter.
class BlockWriter {
 public:
  bool write(const YAML::Node& n) {
    if (!n.IsMap()) return false;
    return map(n, 0);
  }
  std::string& text() { return out_; }

 private:
  static bool plainTag(const YAML::Node& n) { return n.Tag() == "?" || n.Tag().empty(); }
  static bool collectionTag(const YAML::Node& n) {
    const std::string& t = n.Tag();
    return t.empty() || t == "?" || t == "!";
  }
  // Text that is a plain scalar as it stands, in flow context too, and not null or a boolean
  // (numbers, names, run names).
  static bool simple(const std::string& s) {
    if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return false;
    for (char c : s)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '+' ||
            c == '-'))
        return false;
    return s.front() != '-' || (s.size() > 1 && s[1] != ' ');
  }
  static bool hasControl(const std::string& s) {
    return std::any_of(s.begin(), s.end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return u < 32 || u == 127;
    });
  }
  void quoted(const std::string& s) {
    out_ += '"';
    for (char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (c == '\n') {
        out_ += "\\n";
      } else if (c == '\t') {
        out_ += "\\t";
      } else if (u < 32 || u == 127) {
        out_ += fmt::format("\\x{:02x}", u);
      } else {
        out_ += c;
      }
    }
    out_ += '"';
  }
  bool scalar(const YAML::Node& n) {
    const std::string& t = n.Tag();
    const std::string& s = n.Scalar();
    if (t == "?" && !s.empty() && !hasControl(s)) {
      out_ += s;  // plain in the SPEC: plain here
    } else if (t.empty() && simple(s)) {
      out_ += s;  // made by the sweep: numbers and names
    } else if (t == "!" || t.empty() || t == "?") {
      quoted(s);
    } else {
      if (t.find_first_of("<> \t\n") != std::string::npos) return false;
      out_ += "!<" + t + "> ";
      quoted(s);
    }
    return true;
  }
  bool key(const YAML::Node& k) {
    if (!k.IsScalar() || (k.Tag() != "?" && !k.Tag().empty())) return false;
    const std::string& s = k.Scalar();
    if (s.empty() || s.size() > 200 || hasControl(s)) return false;
    if (k.Tag() == "?" || simple(s))
      out_ += s;
    else
      quoted(s);
    out_ += ':';
    return true;
  }
  // A flow list when every item is a simple scalar: [0.4, 0.0, 0.25].
  bool flowList(const YAML::Node& n) {
    for (auto it = n.begin(); it != n.end(); ++it)
      if (!it->IsScalar() || !plainTag(*it) || !simple(it->Scalar())) return false;
    out_ += '[';
    bool first = true;
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!first) out_ += ", ";
      first = false;
      out_ += it->Scalar();
    }
    out_ += ']';
    return true;
  }
  // After "key:" or "-": the value on the same line, or the collection on the next lines.
  bool value(const YAML::Node& v, int indent) {
    switch (v.Type()) {
      case YAML::NodeType::Scalar:
        out_ += ' ';
        if (!scalar(v)) return false;
        out_ += '\n';
        return true;
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined: out_ += " ~\n"; return true;
      case YAML::NodeType::Sequence:
        if (!collectionTag(v)) return false;
        if (v.size() == 0) {
          out_ += " []\n";
          return true;
        }
        out_ += ' ';
        if (flowList(v)) {
          out_ += '\n';
          return true;
        }
        out_.pop_back();
        out_ += '\n';
        return seq(v, indent + 2);
      case YAML::NodeType::Map:
        if (!collectionTag(v)) return false;
        if (v.size() == 0) {
          out_ += " {}\n";
          return true;
        }
        out_ += '\n';
        return map(v, indent + 2);
    }
    return false;
  }
  bool map(const YAML::Node& n, int indent) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      out_.append(static_cast<std::size_t>(indent), ' ');
      if (!key(it->first) || !value(it->second, indent)) return false;
    }
    return true;
  }
  bool seq(const YAML::Node& n, int indent) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      out_.append(static_cast<std::size_t>(indent), ' ');
      out_ += '-';
      if (!value(*it, indent)) return false;
    }
    return true;
  }

  std::string out_;
};

}  // namespace

std::string num(double x) { return fmt::format("{}", x); }

std::string dumpYaml(const YAML::Node& n) {
  BlockWriter w;
  if (w.write(n)) return std::move(w.text());
  YAML::Emitter out;
  emit(out, n);
  return std::string(out.c_str()) + "\n";
}

std::string flowYaml(const YAML::Node& n) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  emit(out, n);
  return out.c_str();
}

}  // namespace impnav::sweep_detail
