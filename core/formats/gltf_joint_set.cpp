// The joints chosen from a glTF model: the common root of the seed nodes, the nodes between,
// depth-first, with unique names and End Sites.
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>

#include "core/formats/gltf_reader.h"

namespace kosei::gltf_detail {

// The lowest common ancestor of `seeds`, or -1 when they have none.
int common_root(const std::vector<int>& seeds, const std::vector<int>& parent) {
  std::vector<int> chain;  // seeds[0] and its ancestors, nearest first
  for (int n = seeds[0]; n >= 0; n = parent[n]) chain.push_back(n);
  std::vector<int> position(parent.size(), -1);
  for (size_t i = 0; i < chain.size(); ++i) position[chain[i]] = static_cast<int>(i);
  int best = 0;
  for (int s : seeds) {
    int n = s;
    while (n >= 0 && position[n] < 0) n = parent[n];
    if (n < 0) return -1;
    best = std::max(best, position[n]);
  }
  return chain[best];
}

// The seeds, the nodes between them and `root`, ordered depth-first from `root`.
JointSet make_joint_set(const Model& model, const std::vector<int>& seeds, int root,
                        const std::vector<int>& parent) {
  std::vector<bool> member(model.nodes.size(), false);
  member[root] = true;
  for (int s : seeds)
    for (int n = s; !member[n]; n = parent[n]) member[n] = true;
  JointSet set;
  set.joint_of.assign(model.nodes.size(), -1);
  std::vector<int> stack{root};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    set.joint_of[n] = static_cast<int>(set.nodes.size());
    set.nodes.push_back(n);
    set.parents.push_back(n == root ? -1 : set.joint_of[parent[n]]);
    const std::vector<int>& kids = model.nodes[n].children;
    for (auto it = kids.rbegin(); it != kids.rend(); ++it)
      if (member[*it]) stack.push_back(*it);
  }
  return set;
}

// Joint names: node names with white space replaced by '_' (BVH names are single words), made
// non-empty and unique.
std::vector<std::string> joint_names(const Model& model, const JointSet& set) {
  std::vector<std::string> names;
  for (int n : set.nodes) {
    std::string name =
        model.nodes[n].name.empty() ? "node" + std::to_string(n) : model.nodes[n].name;
    for (char& c : name)
      if (std::isspace(static_cast<unsigned char>(c))) c = '_';
    while (std::find(names.begin(), names.end(), name) != names.end())
      name += "_" + std::to_string(n);
    names.push_back(std::move(name));
  }
  return names;
}

// The first child of `node` that can stand for an End Site.
int end_site_node(const Model& model, int node, const JointSet& set) {
  for (int c : model.nodes[node].children) {
    const tinygltf::Node& n = model.nodes[c];
    if (set.joint_of[c] < 0 && n.children.empty() && n.mesh < 0 && n.camera < 0 && n.skin < 0)
      return c;
  }
  return -1;
}

}  // namespace kosei::gltf_detail
