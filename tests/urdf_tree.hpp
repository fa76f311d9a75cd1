// A URDF document checked as a ROS tool would read it: an XML parse, then the link/joint tree
// (every joint joins two declared links, every link has at most one parent, exactly one root,
// no loop). Returns "" for a valid tree, else what is wrong.
#pragma once

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <map>
#include <set>
#include <sstream>
#include <string>

namespace granary::testing {

inline std::string urdf_tree_problem(const std::string& urdf, std::string* root_link = nullptr) {
  namespace pt = boost::property_tree;
  pt::ptree doc;
  try {
    std::istringstream in(urdf);
    pt::read_xml(in, doc);
  } catch (const pt::xml_parser_error& e) {
    return std::string("not XML: ") + e.what();
  }
  if (doc.count("robot") != 1 || doc.size() != 1) return "expected one top-level <robot>";
  std::set<std::string> links;
  std::map<std::string, std::string> parent_of;
  for (const auto& [tag, node] : doc.get_child("robot")) {
    if (tag == "link") {
      if (!links.insert(node.get<std::string>("<xmlattr>.name", "")).second) return "a link declared twice";
    }
  }
  for (const auto& [tag, node] : doc.get_child("robot")) {
    if (tag != "joint") continue;
    const std::string parent = node.get<std::string>("parent.<xmlattr>.link", "");
    const std::string child = node.get<std::string>("child.<xmlattr>.link", "");
    if (!links.count(parent) || !links.count(child)) return "joint joins an undeclared link";
    if (parent == child) return "joint from a link to itself";
    if (!parent_of.emplace(child, parent).second) return "link '" + child + "' has two parents";
  }
  std::string root;
  for (const auto& l : links) {
    if (parent_of.count(l)) continue;
    if (!root.empty()) return "two roots: '" + root + "' and '" + l + "'";
    root = l;
  }
  if (root.empty()) return "no root (a loop)";
  for (const auto& l : links) {  // every link reaches the root within |links| steps
    std::string at = l;
    for (std::size_t steps = 0; at != root; ++steps) {
      if (steps > links.size()) return "a loop through '" + l + "'";
      at = parent_of.at(at);
    }
  }
  if (root_link) *root_link = root;
  return "";
}

}  // namespace granary::testing
