// Arms from files: URDF through urdfdom, MJCF through MuJoCo's own parser (mj_loadXML), both
// into a Chain (chain.hpp) by way of buildChain (link_tree.hpp). The bundled arms are
// robots/panda.urdf and robots/ur5e.urdf (docs/arms-from-files.md).
//
// Every failure is one impnav::Error line "FILE: [link|joint 'NAME': ]reason".
#pragma once

#include <filesystem>
#include <string>

#include "impnav/model/chain.hpp"
#include "impnav/model/link_tree.hpp"

namespace impnav {

// URDF text; `origin` names it in messages.
Chain loadUrdfString(const std::string& xml, const std::string& origin,
                     const ChainOptions& options = {});
LinkTree urdfLinkTree(const std::string& xml, const std::string& origin);

// MJCF file (its includes and assets relative to it) or text.
Chain loadMjcfFile(const std::filesystem::path& file, const ChainOptions& options = {});
Chain loadMjcfString(const std::string& xml, const std::string& origin,
                     const ChainOptions& options = {});

// A URDF or MJCF file, told apart by its root element (<robot> or <mujoco>).
Chain loadChainFile(const std::filesystem::path& file, const ChainOptions& options = {});

// The bundled arms: "panda" (tool panda_hand_tcp) and "ur5e" (tool tool0, the flange).
bool isBundledArm(const std::string& name);
std::filesystem::path bundledArmFile(const std::string& name);  // robots/<name>.urdf
Chain loadBundledArm(const std::string& name, ChainOptions options = {});

}  // namespace impnav
