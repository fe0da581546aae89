// Key paths and edits of a scenario tree (src/sweep/key_path.hpp).
#include "key_path.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/io/yaml_reader.hpp"
#include "yaml_text.hpp"

namespace impnav::sweep_detail {
namespace {

// Deletes the mapping key at `path` (nothing when it is not there).
void removeAt(YAML::Node root, const Path& path) {
  if (path.back().index >= 0)
    throw Error(fmt::format("{}: null deletes a key; a list item cannot be deleted (give the "
                            "whole list instead)", pathText(path, path.size())));
  YAML::Node parent;
  try {
    parent = nodeAt(root, path, path.size() - 1, false);
  } catch (const Error&) {
    return;  // nothing there to delete
  }
  if (parent.IsMap()) parent.remove(path.back().key);
}

YAML::Node numberNode(double x) { return YAML::Node(num(x)); }

YAML::Node listNode(const double* x, std::size_t n) {
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (std::size_t i = 0; i < n; ++i) list.push_back(numberNode(x[i]));
  return list;
}

}  // namespace

std::optional<Path> parsePath(std::string_view s) {
  Path out;
  std::size_t i = 0;
  auto isName = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  while (true) {
    const std::size_t begin = i;
    while (i < s.size() && isName(s[i])) ++i;
    if (i == begin) return std::nullopt;
    out.push_back(Seg{std::string(s.substr(begin, i - begin)), -1});
    while (i < s.size() && s[i] == '[') {
      const std::size_t d = ++i;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
      if (i == d || i >= s.size() || s[i] != ']' || i - d > 6) return std::nullopt;
      out.push_back(Seg{"", std::stol(std::string(s.substr(d, i - d)))});
      ++i;
    }
    if (i == s.size()) return out;
    if (s[i] != '.') return std::nullopt;
    ++i;
  }
}


std::string pathText(const Path& p, std::size_t upto) {
  std::string out;
  for (std::size_t i = 0; i < upto && i < p.size(); ++i) {
    if (p[i].index >= 0)
      out += fmt::format("[{}]", p[i].index);
    else
      out += (out.empty() ? "" : ".") + p[i].key;
  }
  return out;
}

YAML::Node nodeAt(YAML::Node root, const Path& path, std::size_t depth, bool create) {
  YAML::Node cur = root;
  for (std::size_t i = 0; i < depth; ++i) {
    const Seg& s = path[i];
    if (s.index < 0) {
      if (!cur.IsMap()) {
        if (create && (cur.IsNull() || !cur.IsDefined()))
          cur = YAML::Node(YAML::NodeType::Map);
        else
          throw Error(fmt::format("{}: cannot set '{}': {} is {}, not a mapping",
                                  pathText(path, path.size()), s.key,
                                  i ? pathText(path, i) : "the scenario", yaml::describe(cur)));
      }
      YAML::Node next = cur[s.key];
      cur.reset(next);
    } else {
      if (!cur.IsSequence())
        throw Error(fmt::format("{}: {} is {}, not a list", pathText(path, path.size()),
                                pathText(path, i), yaml::describe(cur)));
      if (static_cast<std::size_t>(s.index) >= cur.size())
        throw Error(fmt::format("{}: index {} is past the end of {} ({} item{})",
                                pathText(path, path.size()), s.index, pathText(path, i),
                                cur.size(), cur.size() == 1 ? "" : "s"));
      YAML::Node next = cur[static_cast<std::size_t>(s.index)];
      cur.reset(next);
    }
  }
  return cur;
}

void setAt(YAML::Node root, const Path& path, const YAML::Node& value) {
  YAML::Node parent = nodeAt(root, path, path.size() - 1, true);
  const Seg& last = path.back();
  if (last.index < 0) {
    if (!parent.IsMap()) {
      if (parent.IsNull() || !parent.IsDefined())
        parent = YAML::Node(YAML::NodeType::Map);
      else
        throw Error(fmt::format("{}: {} is {}, not a mapping", pathText(path, path.size()),
                                path.size() > 1 ? pathText(path, path.size() - 1) : "the scenario",
                                yaml::describe(parent)));
    }
    parent[last.key] = value;
  } else {
    nodeAt(root, path, path.size(), false);  // checks the index
    parent[static_cast<std::size_t>(last.index)] = value;
  }
}

void mergeInto(YAML::Node target, const YAML::Node& overlay) {
  for (auto it = overlay.begin(); it != overlay.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::optional<Path> path = parsePath(key);
    if (!path) throw Error(fmt::format("'{}' is not a key path", printableExcerpt(key)));
    const YAML::Node value = it->second;
    if (value.IsNull()) {
      removeAt(target, *path);
    } else if (value.IsMap()) {
      YAML::Node sub = nodeAt(target, *path, path->size(), true);
      if (!sub.IsMap()) sub = YAML::Node(YAML::NodeType::Map);
      mergeInto(sub, value);
    } else {
      setAt(target, *path, YAML::Clone(value));
    }
  }
}

YAML::Mark deepestMark(const YAML::Node& root, const Path& path) {
  YAML::Node cur = root;
  for (const Seg& s : path) {
    const YAML::Node& c = cur;
    const auto i = static_cast<std::size_t>(std::max(s.index, 0L));
    if (s.index < 0 ? !c.IsMap() : !(c.IsSequence() && i < c.size())) break;
    const YAML::Node next = s.index < 0 ? c[s.key] : c[i];
    if (!next.IsDefined() || next.Mark().line < 0) break;
    cur.reset(next);
  }
  return cur.Mark();
}

YAML::Node materialize(const Edit& e) {
  switch (e.shape) {
    case Edit::Shape::scalar: return numberNode(e.numbers.at(0));
    case Edit::Shape::list: return listNode(e.numbers.data(), e.numbers.size());
    case Edit::Shape::balls: {
      YAML::Node list(YAML::NodeType::Sequence);
      const auto stride = static_cast<std::size_t>(e.width) + 1;
      for (std::size_t k = 0; k + stride <= e.numbers.size(); k += stride) {
        YAML::Node ball(YAML::NodeType::Map);
        ball.SetStyle(YAML::EmitterStyle::Flow);
        ball["center"] = listNode(e.numbers.data() + k, stride - 1);
        ball["radius"] = numberNode(e.numbers[k + stride - 1]);
        list.push_back(ball);
      }
      return list;
    }
    case Edit::Shape::text: break;
  }
  return YAML::Load(e.value);
}

}  // namespace impnav::sweep_detail
