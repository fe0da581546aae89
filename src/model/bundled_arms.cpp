// The bundled arms (robots/*.urdf) and loadChainFile, which tells URDF from MJCF.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_loader.hpp"

#ifndef IMPNAV_SOURCE_ROBOTS
#define IMPNAV_SOURCE_ROBOTS ""
#endif
#ifndef IMPNAV_INSTALL_ROBOTS
#define IMPNAV_INSTALL_ROBOTS ""
#endif

namespace impnav {
namespace {

struct Bundled {
  const char* name;
  const char* tool;
};
constexpr Bundled kBundled[] = {{"panda", "panda_hand_tcp"}, {"ur5e", "tool0"}};

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot read the file", file.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

bool isBundledArm(const std::string& name) {
  for (const Bundled& b : kBundled)
    if (name == b.name) return true;
  return false;
}

std::filesystem::path bundledArmFile(const std::string& name) {
  if (!isBundledArm(name))
    throw Error(fmt::format("no bundled arm '{}' (bundled: panda, ur5e)", name));
  for (const char* dir : {IMPNAV_SOURCE_ROBOTS, IMPNAV_INSTALL_ROBOTS}) {
    if (!*dir) continue;
    const std::filesystem::path p = std::filesystem::path(dir) / (name + ".urdf");
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) return p;
  }
  throw Error(fmt::format("the bundled arm '{}' is not installed (robots/{}.urdf not found)", name, name));
}

Chain loadBundledArm(const std::string& name, ChainOptions options) {
  const std::filesystem::path file = bundledArmFile(name);
  if (options.tool.empty())
    for (const Bundled& b : kBundled)
      if (name == b.name) options.tool = b.tool;
  return loadChainFile(file, options);
}

Chain loadChainFile(const std::filesystem::path& file, const ChainOptions& options) {
  const std::string text = readFile(file);
  // The root element tells the format: skip the XML declaration, comments and whitespace.
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    } else if (text.compare(i, 4, "<!--") == 0) {
      const auto e = text.find("-->", i + 4);
      i = e == std::string::npos ? text.size() : e + 3;
    } else if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      const auto e = text.find('>', i);
      i = e == std::string::npos ? text.size() : e + 1;
    } else {
      break;
    }
  }
  if (text.compare(i, 6, "<robot") == 0) return loadUrdfString(text, file.string(), options);
  if (text.compare(i, 7, "<mujoco") == 0) return loadMjcfFile(file, options);
  throw Error(fmt::format("{}: not a robot file (expected XML with a <robot> (URDF) or <mujoco> "
                          "(MJCF) root element)", file.string()));
}

}  // namespace impnav
