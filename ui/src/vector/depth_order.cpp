#include "vector/depth_order.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <optional>
#include <utility>

namespace rotlab::ui::depth {

namespace {

using Kind = Primitive::Kind;

// A plane dot(normal, x) + offset = 0 with a unit normal; "front" is where the normal points.
struct Plane {
  Vec3 normal{0.0};
  double offset = 0.0;
  double distance(const Vec3& p) const { return glm::dot(normal, p) + offset; }
};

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

// Newell's normal of a polygon: twice its area times its unit normal (exact for planar ones).
Vec3 newellNormal(const std::vector<Vec3>& points) {
  Vec3 n{0.0};
  for (std::size_t i = 0; i < points.size(); ++i) n += glm::cross(points[i], points[(i + 1) % points.size()]);
  return n;
}

Plane planeOf(const Primitive& face) {
  const Vec3 n = newellNormal(face.points);
  Vec3 centre{0.0};
  for (const Vec3& p : face.points) centre += p;
  centre *= 1.0 / static_cast<double>(face.points.size());
  Plane plane;
  plane.normal = n * (1.0 / glm::length(n));
  plane.offset = -glm::dot(plane.normal, centre);
  return plane;
}

// A primitive cut by a plane, given its points' signed distances and sides (+1, 0, -1): the
// piece on the front side and the piece on the back side (empty when too small to draw).
void cutAt(const Primitive& p, const std::vector<double>& distances, const std::vector<int>& sides, Primitive& front,
           Primitive& back) {
  front = {p.kind, {}, p.look, p.reach_px};
  back = {p.kind, {}, p.look, p.reach_px};
  const std::size_t n = p.points.size();
  const std::size_t edges = p.kind == Kind::Face ? n : n - 1;  // a segment is not closed
  for (std::size_t i = 0; i < n; ++i) {
    if (sides[i] >= 0) front.points.push_back(p.points[i]);
    if (sides[i] <= 0) back.points.push_back(p.points[i]);
    if (i >= edges) continue;
    const std::size_t j = (i + 1) % n;
    if (sides[i] * sides[j] < 0) {
      const double t = distances[i] / (distances[i] - distances[j]);
      const Vec3 cut = p.points[i] + (p.points[j] - p.points[i]) * t;
      front.points.push_back(cut);
      back.points.push_back(cut);
    }
  }
  const std::size_t least = p.kind == Kind::Face ? 3 : 2;
  if (front.points.size() < least) front.points.clear();
  if (back.points.size() < least) back.points.clear();
}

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


// Newell, Newell and Sancha's depth sort (1972): primitives sorted by their farthest point;
// the farthest is drawn once no primitive that overlaps its depth range could be hidden by
// it: they are apart in the picture, it lies behind the other's plane, the other lies in
// front of its plane, or their pictures do not overlap. Otherwise the other goes first, and
// a cycle (one that went first once already) or two faces through each other are cut at a
// plane. Cuts happen only where the picture needs them, so far fewer than in a BSP tree.
class DepthSorter {
 public:
  DepthSorter(Projection projection, const ToPicture& to_picture, const FromPicture& from_picture, double tolerance)
      : projection_(projection), to_picture_(to_picture), from_picture_(from_picture), tolerance_(tolerance) {}

  // The primitives back to front, or nothing when the sort took too many steps or met a cycle
  // that p and q cannot cut (then the caller orders them by the tree).
  std::optional<std::vector<Primitive>> sort(std::vector<Primitive> primitives) {
    items_.clear();
    for (Primitive& p : primitives) items_.push_back(makeItem(std::move(p)));
    // pending: the next to draw at the back; sorted by far depth, the farthest last.
    std::vector<std::size_t> pending(items_.size());
    for (std::size_t i = 0; i < pending.size(); ++i) pending[i] = pending.size() - 1 - i;
    std::stable_sort(pending.begin(), pending.end(),
                     [&](std::size_t a, std::size_t b) { return items_[a].far < items_[b].far; });
    const std::size_t step_limit = 40 * items_.size() + 1000;
    // A pane takes 2-30 million comparisons (tens of ms each million); past this the tree is
    // quicker.
    constexpr std::size_t kComparisonBudget = 150'000'000;
    comparisons_ = 0;
    std::vector<Primitive> out;
    out.reserve(items_.size());
    for (std::size_t steps = 0; !pending.empty(); ++steps) {
      if (steps > step_limit || comparisons_ > kComparisonBudget) return std::nullopt;
      const std::size_t p = pending.back();
      bool draw = true;
      for (std::size_t j = pending.size() - 1; j-- > 0;) {
        const std::size_t q = pending[j];
        if (items_[q].far <= items_[p].near + tolerance_) {  // q is nearer than p: p hides nothing of it
          if (!items_[q].waiting) break;  // and so are all before it (those not waiting are sorted)
          continue;
        }
        if (canDrawBefore(items_[p], items_[q])) continue;
        if (!items_[q].waiting && canDrawBefore(items_[q], items_[p])) {
          items_[q].waiting = true;  // q goes first
          pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(j));
          pending.push_back(q);
          draw = false;
          break;
        }
        if (!cut(p, q, pending) && !cutTheCycle(p, q, pending)) return std::nullopt;
        draw = false;
        break;
      }
      if (draw) {
        out.push_back(std::move(items_[p].primitive));
        pending.pop_back();
      }
    }
    return out;
  }

 private:
  struct Item {
    Primitive primitive;
    std::vector<glm::dvec2> picture;  // the points in the picture
    double near = 0.0, far = 0.0;      // distances in front of the eye
    glm::dvec2 lo{0.0}, hi{0.0};      // the picture's bounding box, grown by the reach
    bool has_plane = false;           // a face: its plane, and the eye's side of it (+1, -1, 0: edge-on)
    Plane plane;
    int eye_side = 0;
    // Moved in front of others and not drawn yet: it waits at the end of the pending list; one
    // that must go in front of a waiting one closes a cycle.
    bool waiting = false;
  };

  Item makeItem(Primitive p) const {
    Item item;
    item.near = 1e300;
    item.far = -1e300;
    item.lo = glm::dvec2(1e300);
    item.hi = glm::dvec2(-1e300);
    for (const Vec3& q : p.points) {
      item.near = std::min(item.near, -q.z);
      item.far = std::max(item.far, -q.z);
      const glm::dvec2 at = to_picture_(q);
      item.picture.push_back(at);
      item.lo = glm::min(item.lo, at);
      item.hi = glm::max(item.hi, at);
    }
    item.lo -= glm::dvec2(p.reach_px);
    item.hi += glm::dvec2(p.reach_px);
    if (p.kind == Kind::Face) {
      item.has_plane = true;
      item.plane = planeOf(p);
      const double eye = projection_ == Projection::Perspective ? item.plane.offset : item.plane.normal.z;
      item.eye_side = eye > tolerance_ ? 1 : (eye < -tolerance_ ? -1 : 0);
    }
    item.primitive = std::move(p);
    return item;
  }

  // Whether every point of `a` lies in b's plane.
  bool inPlane(const Item& a, const Item& b) const {
    for (const Vec3& q : a.primitive.points)
      if (std::abs(b.plane.distance(q)) > tolerance_) return false;
    return true;
  }

  // Whether every point of `a` lies on the eye's side (or the far side) of b's plane.
  bool allOnSide(const Item& a, const Item& b, bool eye_side) const {
    for (const Vec3& q : a.primitive.points) {
      const double d = b.plane.distance(q) * b.eye_side;
      if (eye_side ? d < -tolerance_ : d > tolerance_) return false;
    }
    return true;
  }

  // Whether drawing a, then b over it, shows what the eye sees: a hides nothing of b.
  bool canDrawBefore(const Item& a, const Item& b) const {
    ++comparisons_;
    constexpr double kTouching = 1e-6;
    if (a.hi.x <= b.lo.x + kTouching || b.hi.x <= a.lo.x + kTouching || a.hi.y <= b.lo.y + kTouching || b.hi.y <= a.lo.y + kTouching)
      return true;
    // Lines and markers in a face's plane come after the face.
    if (!a.has_plane && b.has_plane && inPlane(a, b)) return false;
    if (a.has_plane && !b.has_plane && inPlane(b, a)) return true;
    if (b.has_plane && b.eye_side != 0 && allOnSide(a, b, false)) return true;
    if (a.has_plane && a.eye_side != 0 && allOnSide(b, a, true)) return true;
    if (!a.has_plane && !b.has_plane) return true;  // lines and markers: by depth
    if ((a.has_plane && a.eye_side == 0) || (b.has_plane && b.eye_side == 0)) return true;  // edge-on: no area
    if (!picturesOverlap(a, b)) return true;
    if (a.has_plane && b.has_plane) return !inFrontWhereTheyOverlap(a, b);
    if (a.has_plane && b.primitive.kind == Kind::Segment) {
      const Side side = lineAgainstFace(b, a);
      return side == Side::InFront || side == Side::Apart;
    }
    if (b.has_plane && a.primitive.kind == Kind::Segment) {
      const Side side = lineAgainstFace(a, b);
      return side == Side::Behind || side == Side::Apart;
    }
    return false;
  }

  enum class Side { Apart, InFront, Behind, Across };

  // Where the line's middle line is inside the face's picture (the line clipped to the planes
  // through the eye and the face's edges): in front of the face's plane, behind it, across it,
  // or nowhere (apart).
  Side lineAgainstFace(const Item& line, const Item& face) const {
    const Vec3 a = line.primitive.points[0], b = line.primitive.points[1];
    const std::vector<Vec3>& corners = face.primitive.points;
    Vec3 centre(0.0);
    for (const Vec3& c : corners) centre += c;
    centre /= static_cast<double>(corners.size());
    double t0 = 0.0, t1 = 1.0;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Vec3& p = corners[i];
      const Vec3& q = corners[(i + 1) % corners.size()];
      // The plane through the eye and the edge (parallel: through the edge along the view).
      const Vec3 base = projection_ == Projection::Perspective ? Vec3(0.0) : p;
      Vec3 normal = projection_ == Projection::Perspective ? glm::cross(p, q) : glm::cross(q - p, Vec3(0.0, 0.0, 1.0));
      if (glm::dot(normal, centre - base) < 0.0) normal = -normal;
      const double da = glm::dot(normal, a - base), db = glm::dot(normal, b - base);
      if (da < 0.0 && db < 0.0) return Side::Apart;
      if (da < 0.0) t0 = std::max(t0, da / (da - db));
      else if (db < 0.0) t1 = std::min(t1, da / (da - db));
      if (t0 >= t1) return Side::Apart;
    }
    const double da = face.plane.distance(a + (b - a) * t0) * face.eye_side;
    const double db = face.plane.distance(a + (b - a) * t1) * face.eye_side;
    if (da >= -tolerance_ && db >= -tolerance_) return Side::InFront;
    if (da <= tolerance_ && db <= tolerance_) return Side::Behind;
    return Side::Across;
  }

  // Whether face a is nearer than face b anywhere their pictures overlap: the depths of the two
  // planes compared along the eye's rays through the corners of the overlap (two planes that
  // do not cross there keep one order over all of it).
  bool inFrontWhereTheyOverlap(const Item& a, const Item& b) const {
    if (a.eye_side == 0 || b.eye_side == 0) return false;  // edge-on: a line in the picture, hides nothing
    std::vector<glm::dvec2> overlap = a.picture;
    const std::vector<glm::dvec2>& clip = b.picture;
    double area2 = 0.0;
    for (std::size_t i = 0; i < clip.size(); ++i) {
      const glm::dvec2 u = clip[i], v = clip[(i + 1) % clip.size()];
      area2 += u.x * v.y - v.x * u.y;
    }
    const double orientation = area2 >= 0.0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < clip.size() && !overlap.empty(); ++i) {  // Sutherland-Hodgman
      const glm::dvec2 u = clip[i], v = clip[(i + 1) % clip.size()];
      const auto inside = [&](const glm::dvec2& x) {
        return orientation * ((v.x - u.x) * (x.y - u.y) - (v.y - u.y) * (x.x - u.x));
      };
      std::vector<glm::dvec2> out;
      for (std::size_t k = 0; k < overlap.size(); ++k) {
        const glm::dvec2 x = overlap[k], y = overlap[(k + 1) % overlap.size()];
        const double dx = inside(x), dy = inside(y);
        if (dx >= 0.0) out.push_back(x);
        if ((dx >= 0.0) != (dy >= 0.0)) out.push_back(x + (y - x) * (dx / (dx - dy)));
      }
      overlap = std::move(out);
    }
    if (overlap.size() < 3) return false;
    glm::dvec2 centre(0.0);
    for (const glm::dvec2& x : overlap) centre += x;
    centre /= static_cast<double>(overlap.size());
    overlap.push_back(centre);
    for (const glm::dvec2& x : overlap) {
      // Pulled a little towards the centre: the corners lie on both outlines.
      const Ray ray = from_picture_(x + (centre - x) * 1e-3);
      const double ta = alongRay(ray, a.plane), tb = alongRay(ray, b.plane);
      if (ta < tb - 1e-9 * std::max(1.0, std::abs(tb))) return true;
    }
    return false;
  }

  static double alongRay(const Ray& ray, const Plane& plane) {
    const double along = glm::dot(plane.normal, ray.direction);
    if (std::abs(along) < 1e-300) return 1e300;
    return -(glm::dot(plane.normal, ray.origin) + plane.offset) / along;
  }

  // The separating axis test on the pictures (convex), grown by both reaches.
  static bool picturesOverlap(const Item& a, const Item& b) {
    constexpr double kTouching = 1e-6;  // px: pictures that only touch do not overlap
    const double gap = a.primitive.reach_px + b.primitive.reach_px;
    const auto separates = [&](const Item& edges_of, const Item& other) {
      const std::vector<glm::dvec2>& e = edges_of.picture;
      const std::size_t n = e.size();
      if (n < 2) return false;
      for (std::size_t i = 0; i < (n == 2 ? 1 : n); ++i) {
        const glm::dvec2 d = e[(i + 1) % n] - e[i];
        glm::dvec2 axis(-d.y, d.x);
        const double length = glm::length(axis);
        if (length < 1e-12) continue;
        axis /= length;
        double lo_a = 1e300, hi_a = -1e300, lo_b = 1e300, hi_b = -1e300;
        for (const glm::dvec2& q : e) lo_a = std::min(lo_a, glm::dot(q, axis)), hi_a = std::max(hi_a, glm::dot(q, axis));
        for (const glm::dvec2& q : other.picture)
          lo_b = std::min(lo_b, glm::dot(q, axis)), hi_b = std::max(hi_b, glm::dot(q, axis));
        if (hi_a + gap <= lo_b + kTouching || hi_b + gap <= lo_a + kTouching) return true;
      }
      return false;
    };
    return !separates(a, b) && !separates(b, a);
  }

  // A cycle through p, q and the ones waiting (each must go before the next): cuts one of them
  // that crosses another's plane. False when none does.
  bool cutTheCycle(std::size_t p, std::size_t q, std::vector<std::size_t>& pending) {
    std::vector<std::size_t> cycle{p, q};
    for (std::size_t k = pending.size(); k-- > 0 && items_[pending[k]].waiting;) cycle.push_back(pending[k]);
    for (std::size_t a : cycle)
      for (std::size_t b : cycle)
        if (a != b && cut(a, b, pending)) return true;
    // No plane of the cycle cuts another of it: its largest member in the picture is halved
    // across the view instead, which narrows its overlaps until the cycle opens.
    std::size_t largest = cycle.front();
    double largest_px = -1.0;
    for (std::size_t c : cycle) {
      const double px = glm::length(items_[c].hi - items_[c].lo);
      if (px > largest_px) largest_px = px, largest = c;
    }
    return halveAcrossTheView(largest, pending);
  }

  // Cuts a primitive in two by a plane along the view through its middle, across the line
  // between its two farthest-apart points. False when it is too small to matter.
  bool halveAcrossTheView(std::size_t victim, std::vector<std::size_t>& pending) {
    const std::vector<Vec3>& points = items_[victim].primitive.points;
    if (points.size() < 2 || glm::length(items_[victim].hi - items_[victim].lo) - 2.0 * items_[victim].primitive.reach_px < 0.5)
      return false;
    Vec3 u = points[0], v = points[1];
    for (std::size_t i = 0; i < points.size(); ++i)
      for (std::size_t j = i + 1; j < points.size(); ++j)
        if (glm::length(points[i] - points[j]) > glm::length(u - v)) u = points[i], v = points[j];
    const Vec3 middle = 0.5 * (u + v);
    Plane plane;
    if (projection_ == Projection::Perspective) {  // through the eye and the middle
      plane.normal = (u - v) - middle * (glm::dot(u - v, middle) / glm::dot(middle, middle));
      plane.offset = 0.0;
    } else {  // along the view (z) through the middle
      plane.normal = Vec3((u - v).x, (u - v).y, 0.0);
      plane.offset = -glm::dot(plane.normal, middle);
    }
    const double length = glm::length(plane.normal);
    if (!(length > 0.0)) return false;
    plane.normal /= length;
    plane.offset /= length;
    std::vector<double> distances;
    std::vector<int> sides;
    for (const Vec3& x : points) {
      distances.push_back(plane.distance(x));
      sides.push_back(distances.back() > tolerance_ ? 1 : (distances.back() < -tolerance_ ? -1 : 0));
    }
    Primitive front, back;
    cutAt(items_[victim].primitive, distances, sides, front, back);
    if (front.points.empty() || back.points.empty()) return false;
    std::vector<Primitive> pieces;
    pieces.push_back(std::move(front));
    pieces.push_back(std::move(back));
    replace(victim, std::move(pieces), pending);
    return true;
  }

  // Cuts p at q's plane, or q at p's, when one crosses the other's plane; the pieces take its
  // place in `pending`. False when neither crosses.
  bool cut(std::size_t p, std::size_t q, std::vector<std::size_t>& pending) {
    const auto tryCut = [&](std::size_t victim, std::size_t by) {
      if (!items_[by].has_plane) return false;
      const Plane plane = items_[by].plane;
      std::vector<double> distances;
      std::vector<int> sides;
      bool any_front = false, any_back = false;
      for (const Vec3& x : items_[victim].primitive.points) {
        distances.push_back(plane.distance(x));
        sides.push_back(distances.back() > tolerance_ ? 1 : (distances.back() < -tolerance_ ? -1 : 0));
        any_front = any_front || sides.back() > 0;
        any_back = any_back || sides.back() < 0;
      }
      if (!(any_front && any_back)) return false;
      Primitive front, back;
      cutAt(items_[victim].primitive, distances, sides, front, back);
      std::vector<Primitive> pieces;
      for (Primitive* piece : {&front, &back})
        if (!piece->points.empty()) pieces.push_back(std::move(*piece));
      replace(victim, std::move(pieces), pending);
      return true;
    };
    return tryCut(p, q) || tryCut(q, p);
  }

  // The pieces take the victim's place in `pending`: in the far-depth order (the farthest
  // last), before the waiting ones.
  void replace(std::size_t victim, std::vector<Primitive> pieces, std::vector<std::size_t>& pending) {
    const auto at = std::find(pending.begin(), pending.end(), victim);
    if (at != pending.end()) pending.erase(at);
    for (Primitive& piece : pieces) {
      const std::size_t index = items_.size();
      items_.push_back(makeItem(std::move(piece)));
      std::size_t k = 0;
      while (k < pending.size() && items_[pending[k]].far < items_[index].far && !items_[pending[k]].waiting) ++k;
      pending.insert(pending.begin() + static_cast<std::ptrdiff_t>(k), index);
    }
  }

  Projection projection_;
  const ToPicture& to_picture_;
  const FromPicture& from_picture_;
  double tolerance_;
  std::vector<Item> items_;
  mutable std::size_t comparisons_ = 0;  // canDrawBefore calls of this sort
};

}  // namespace

std::vector<Primitive> backToFront(std::vector<Primitive> primitives, Projection projection, const ToPicture& to_picture,
                                   const FromPicture& from_picture) {
  double extent = 0.0;
  for (const Primitive& p : primitives)
    for (const Vec3& q : p.points) extent = std::max({extent, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
  if (!(extent > 0.0) || !std::isfinite(extent)) extent = 1.0;
  const double tolerance = 1e-9 * extent;
  const double least_area2 = 1e-20 * extent * extent;  // twice a face's area, below which it draws nothing
  const auto drawsNothing = [&](const Primitive& p) {
    if (p.kind != Kind::Face) return p.points.empty();
    return p.points.size() < 3 || !(glm::length(newellNormal(p.points)) > least_area2);
  };
  primitives.erase(std::remove_if(primitives.begin(), primitives.end(), drawsNothing), primitives.end());

  // The tree's pieces carry the index of the primitive they come from in `look`. A face whose
  // corners are not in one plane (a bent quad) goes in as a fan of triangles: each face of
  // the tree must lie in its own plane.
  std::vector<Primitive> pieces;
  pieces.reserve(primitives.size());
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const Primitive& p = primitives[i];
    if (p.kind == Kind::Face && p.points.size() > 3) {
      const Plane plane = planeOf(p);
      const bool planar = std::all_of(p.points.begin(), p.points.end(),
                                      [&](const Vec3& q) { return std::abs(plane.distance(q)) <= tolerance; });
      if (!planar) {
        for (std::size_t k = 1; k + 1 < p.points.size(); ++k) {
          Primitive triangle{Kind::Face, {p.points[0], p.points[k], p.points[k + 1]}, i, p.reach_px};
          if (!drawsNothing(triangle)) pieces.push_back(std::move(triangle));
        }
        continue;
      }
    }
    pieces.push_back({p.kind, p.points, i, p.reach_px});
  }

  // Everything in front of the eye: the depth sort; otherwise, or when it gives up, the tree.
  const bool in_front = std::all_of(pieces.begin(), pieces.end(), [&](const Primitive& p) {
    return std::all_of(p.points.begin(), p.points.end(), [&](const Vec3& q) { return q.z < -tolerance; });
  });
  if (in_front) {
    std::optional<std::vector<Primitive>> sorted = DepthSorter(projection, to_picture, from_picture, tolerance).sort(pieces);
    if (sorted) {
      for (Primitive& p : *sorted) p.look = primitives[p.look].look;
      return std::move(*sorted);
    }
  }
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

  for (Primitive& p : ordered) p.look = primitives[p.look].look;
  return ordered;
}

}  // namespace rotlab::ui::depth
