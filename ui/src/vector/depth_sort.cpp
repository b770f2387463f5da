#include "vector/depth_planes.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rotlab::ui::depth::detail {

namespace {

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

std::optional<std::vector<Primitive>> orderByDepthSort(std::vector<Primitive> pieces, Projection projection,
                                                       const ToPicture& to_picture, const FromPicture& from_picture,
                                                       double tolerance) {
  return DepthSorter(projection, to_picture, from_picture, tolerance).sort(std::move(pieces));
}

}  // namespace rotlab::ui::depth::detail
