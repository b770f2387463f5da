#include "vector/depth_planes.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <utility>

namespace rotlab::ui::depth::detail {

namespace {

// A node of the tree: its plane and what lies in it, or (a leaf: no faces left) lines and
// markers only, already ordered far to near.
struct Node {
  Plane plane;
  bool leaf = false;
  std::vector<Primitive> in_plane;
  int front = -1;
  int back = -1;
};

// SplitMix64: a small generator whose sequence is the same on every platform.
class Random {
 public:
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_ = 0x726f746c6162ull;
};

class TreeBuilder {
 public:
  explicit TreeBuilder(double tolerance) : tolerance_(tolerance) {}

  // The tree of the primitives; returns the root's index in nodes().
  int build(std::vector<Primitive> primitives) {
    struct Work {
      std::vector<Primitive> primitives;
      int parent;
      bool front;
    };
    std::vector<Work> work;
    work.push_back({std::move(primitives), -1, false});
    int root = -1;
    while (!work.empty()) {
      Work w = std::move(work.back());
      work.pop_back();
      if (w.primitives.empty()) continue;
      const int index = static_cast<int>(nodes_.size());
      nodes_.emplace_back();
      if (w.parent < 0) root = index;
      else (w.front ? nodes_[w.parent].front : nodes_[w.parent].back) = index;
      std::vector<Primitive> front, back;
      partition(index, std::move(w.primitives), front, back);
      work.push_back({std::move(front), index, true});
      work.push_back({std::move(back), index, false});
    }
    return root;
  }

  std::vector<Node>& nodes() { return nodes_; }

 private:
  int sideOf(double distance) const { return distance > tolerance_ ? 1 : (distance < -tolerance_ ? -1 : 0); }

  // A splitter that cuts few primitives and halves the rest: the best of a few faces picked
  // at random, each judged on a sample of the list.
  std::size_t chooseSplitter(const std::vector<Primitive>& list, const std::vector<std::size_t>& faces) {
    constexpr std::size_t kCandidates = 20, kSample = 256;
    if (faces.size() == 1) return faces.front();
    std::size_t best = faces[random_.below(faces.size())];
    double best_score = 1e300;
    for (std::size_t c = 0; c < std::min(kCandidates, faces.size()); ++c) {
      const std::size_t candidate = c == 0 ? best : faces[random_.below(faces.size())];
      const Plane plane = planeOf(list[candidate]);
      int cut = 0, in_front = 0, behind = 0;
      for (std::size_t s = 0; s < std::min(kSample, list.size()); ++s) {
        const Primitive& p = list[list.size() <= kSample ? s : random_.below(list.size())];
        bool any_front = false, any_back = false;
        for (const Vec3& q : p.points) {
          const int side = sideOf(plane.distance(q));
          any_front = any_front || side > 0;
          any_back = any_back || side < 0;
        }
        cut += any_front && any_back;
        in_front += any_front && !any_back;
        behind += any_back && !any_front;
      }
      const double score = 1000.0 * cut + std::abs(in_front - behind);
      if (score < best_score) best_score = score, best = candidate;
    }
    return best;
  }

  // Fills node `index` from the list and sends the rest to `front` and `back`, cut where needed.
  void partition(int index, std::vector<Primitive> list, std::vector<Primitive>& front, std::vector<Primitive>& back) {
    std::vector<std::size_t> faces;
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].kind == Kind::Face) faces.push_back(i);
    Node& node = nodes_[static_cast<std::size_t>(index)];
    if (faces.empty()) {  // lines and markers only: they hide little of each other; by mean depth
      node.leaf = true;
      std::vector<std::pair<double, std::size_t>> order;
      for (std::size_t i = 0; i < list.size(); ++i) {
        double z = 0.0;
        for (const Vec3& p : list[i].points) z += p.z;
        order.emplace_back(z / static_cast<double>(list[i].points.size()), i);
      }
      std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [z, i] : order) node.in_plane.push_back(std::move(list[i]));
      return;
    }
    const std::size_t splitter = chooseSplitter(list, faces);
    node.plane = planeOf(list[splitter]);
    const Plane plane = node.plane;
    std::vector<Primitive> lines_in_plane;
    std::vector<double> distances;
    std::vector<int> sides;
    for (std::size_t k = 0; k < list.size(); ++k) {
      Primitive& p = list[k];
      if (k == splitter) {  // in its own plane, whatever rounding says
        node.in_plane.push_back(std::move(p));
        continue;
      }
      distances.clear();
      sides.clear();
      bool any_front = false, any_back = false;
      for (const Vec3& q : p.points) {
        distances.push_back(plane.distance(q));
        sides.push_back(sideOf(distances.back()));
        any_front = any_front || sides.back() > 0;
        any_back = any_back || sides.back() < 0;
      }
      if (!any_front && !any_back) {
        (p.kind == Kind::Face ? node.in_plane : lines_in_plane).push_back(std::move(p));
      } else if (!any_back) {
        front.push_back(std::move(p));
      } else if (!any_front) {
        back.push_back(std::move(p));
      } else {
        Primitive f, b;
        cutAt(p, distances, sides, f, b);
        if (!f.points.empty()) front.push_back(std::move(f));
        if (!b.points.empty()) back.push_back(std::move(b));
      }
    }
    for (Primitive& l : lines_in_plane) node.in_plane.push_back(std::move(l));
  }

  double tolerance_;
  Random random_;
  std::vector<Node> nodes_;
};


}  // namespace

std::vector<Primitive> orderByTree(std::vector<Primitive> pieces, Projection projection, double tolerance) {
  TreeBuilder builder(tolerance);
  const int root = builder.build(std::move(pieces));
  std::vector<Node>& nodes = builder.nodes();

  // Walk from the far side of each plane to the eye's side: far subtree, the plane, near subtree.
  std::vector<Primitive> ordered;
  std::vector<std::pair<int, bool>> stack;  // node, its own primitives are due
  stack.emplace_back(root, false);
  while (!stack.empty()) {
    const auto [index, due] = stack.back();
    stack.pop_back();
    if (index < 0) continue;
    Node& node = nodes[static_cast<std::size_t>(index)];
    if (due || node.leaf) {
      ordered.insert(ordered.end(), std::make_move_iterator(node.in_plane.begin()),
                     std::make_move_iterator(node.in_plane.end()));
      continue;
    }
    // The eye: the origin (perspective) or infinitely far along +z (parallel).
    const double eye_side = projection == Projection::Perspective ? node.plane.offset : node.plane.normal.z;
    const int nearer = eye_side >= 0.0 ? node.front : node.back;
    const int farther = eye_side >= 0.0 ? node.back : node.front;
    stack.emplace_back(nearer, false);
    stack.emplace_back(index, true);
    stack.emplace_back(farther, false);
  }

  return ordered;
}

}  // namespace rotlab::ui::depth::detail
