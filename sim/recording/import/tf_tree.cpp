#include "sim/recording/import/tf_tree.h"

#include <algorithm>
#include <set>

namespace millimap {

std::string StripFrameSlash(const std::string& frame) {
  size_t start = 0;
  while (start < frame.size() && frame[start] == '/') ++start;
  return frame.substr(start);
}

Eigen::Isometry3d ToIsometry(const RosTransform& t) {
  Eigen::Quaterniond q(t.rotation[3], t.rotation[0], t.rotation[1], t.rotation[2]);
  if (q.norm() == 0) q = Eigen::Quaterniond::Identity();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.translation[0], t.translation[1], t.translation[2]);
  return out;
}

void TfTree::Add(const RosTransformStamped& transform, bool is_static, double time) {
  const std::string child = StripFrameSlash(transform.child_frame_id);
  const std::string parent = StripFrameSlash(transform.header.frame_id);
  if (child.empty() || parent.empty() || child == parent) return;
  auto [it, inserted] = edges_.try_emplace(child);
  Edge& edge = it->second;
  if (inserted) {
    edge.parent = parent;
    edge.is_static = is_static;
  } else if (edge.parent != parent) {
    return;
  }
  const Sample sample{time, ToIsometry(transform.transform)};
  if (edge.is_static) {
    edge.samples.assign(1, sample);  // the latest static transform wins, as in tf2
    return;
  }
  auto at = std::upper_bound(edge.samples.begin(), edge.samples.end(), time,
                             [](double t, const Sample& s) { return t < s.time; });
  edge.samples.insert(at, sample);
}

bool TfTree::HasFrame(const std::string& frame) const {
  const std::string name = StripFrameSlash(frame);
  if (edges_.count(name)) return true;
  for (const auto& [child, edge] : edges_) {
    if (edge.parent == name) return true;
  }
  return false;
}

std::vector<std::string> TfTree::Frames() const {
  std::set<std::string> frames;
  for (const auto& [child, edge] : edges_) {
    frames.insert(child);
    frames.insert(edge.parent);
  }
  return {frames.begin(), frames.end()};
}

std::vector<std::string> TfTree::PathToRoot(const std::string& frame) const {
  std::vector<std::string> path{frame};
  for (auto it = edges_.find(frame); it != edges_.end(); it = edges_.find(it->second.parent)) {
    if (std::find(path.begin(), path.end(), it->second.parent) != path.end()) break;  // a loop
    path.push_back(it->second.parent);
  }
  return path;
}

Eigen::Isometry3d TfTree::EdgeAt(const Edge& edge, double time) const {
  const std::vector<Sample>& s = edge.samples;
  if (time <= s.front().time) return s.front().parent_from_child;
  if (time >= s.back().time) return s.back().parent_from_child;
  const auto after = std::upper_bound(s.begin(), s.end(), time,
                                      [](double t, const Sample& x) { return t < x.time; });
  const Sample& a = *(after - 1);
  const Sample& b = *after;
  const double u = (time - a.time) / (b.time - a.time);
  const Eigen::Quaterniond qa(a.parent_from_child.linear());
  const Eigen::Quaterniond qb(b.parent_from_child.linear());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = qa.slerp(u, qb).toRotationMatrix();
  out.translation() = (1 - u) * a.parent_from_child.translation() +
                      u * b.parent_from_child.translation();
  return out;
}

bool TfTree::SplitPath(const std::string& target, const std::string& source,
                       std::vector<std::string>* up_from_source,
                       std::vector<std::string>* up_from_target) const {
  const std::vector<std::string> from_source = PathToRoot(StripFrameSlash(source));
  const std::vector<std::string> from_target = PathToRoot(StripFrameSlash(target));
  for (size_t i = 0; i < from_source.size(); ++i) {
    const auto j = std::find(from_target.begin(), from_target.end(), from_source[i]);
    if (j == from_target.end()) continue;
    up_from_source->assign(from_source.begin(), from_source.begin() + i);
    up_from_target->assign(from_target.begin(), j);
    return true;
  }
  return false;
}

std::optional<Eigen::Isometry3d> TfTree::Lookup(const std::string& target,
                                                const std::string& source, double time) const {
  std::vector<std::string> up_source, up_target;
  if (!SplitPath(target, source, &up_source, &up_target)) return std::nullopt;
  // ancestor <- source and ancestor <- target, composed edge by edge.
  auto chain = [&](const std::vector<std::string>& frames) {
    Eigen::Isometry3d ancestor_from_frame = Eigen::Isometry3d::Identity();
    for (const std::string& frame : frames) {
      ancestor_from_frame = EdgeAt(edges_.at(frame), time) * ancestor_from_frame;
    }
    return ancestor_from_frame;
  };
  return chain(up_target).inverse() * chain(up_source);
}

std::vector<double> TfTree::DynamicTimes(const std::string& target,
                                         const std::string& source) const {
  std::vector<std::string> up_source, up_target;
  std::vector<double> times;
  if (!SplitPath(target, source, &up_source, &up_target)) return times;
  up_source.insert(up_source.end(), up_target.begin(), up_target.end());
  for (const std::string& frame : up_source) {
    const Edge& edge = edges_.at(frame);
    if (edge.is_static) continue;
    for (const Sample& s : edge.samples) times.push_back(s.time);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace millimap
