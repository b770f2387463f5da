// The painter's order of the vector figures (ui/src/vector/depth_order.hpp) against a
// z-buffer: for random faces that cross and overlap each other (and the classic cycle of
// three bars), painting the returned pieces in order must show at every sample point the face
// a z-buffer shows there, the pieces of each face must cover exactly its area, and a line
// must come after the faces it lies in front of and before the faces in front of it.

#include "vector/depth_order.hpp"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace depth_order_test {  // named: the test files share one unity source

using rotlab::Vec3;
using rotlab::ui::depth::backToFront;
using rotlab::ui::depth::FromPicture;
using rotlab::ui::depth::Primitive;
using rotlab::ui::depth::Projection;
using rotlab::ui::depth::Ray;
using rotlab::ui::depth::ToPicture;
using Kind = Primitive::Kind;

constexpr double kPixelsPerUnit = 100.0;  // picture = 100 * (x / -z, -y / -z) (perspective)

struct Camera {
  Projection projection;
  ToPicture to_picture;
  FromPicture from_picture;
};

Camera perspective() {
  return {Projection::Perspective,
          [](const Vec3& e) { return glm::dvec2(kPixelsPerUnit * e.x / -e.z, -kPixelsPerUnit * e.y / -e.z); },
          [](const glm::dvec2& p) {
            return Ray{Vec3(0.0), Vec3(p.x / kPixelsPerUnit, -p.y / kPixelsPerUnit, -1.0)};
          }};
}

Camera parallel() {
  return {Projection::Parallel, [](const Vec3& e) { return glm::dvec2(kPixelsPerUnit * e.x, -kPixelsPerUnit * e.y); },
          [](const glm::dvec2& p) {
            return Ray{Vec3(p.x / kPixelsPerUnit, -p.y / kPixelsPerUnit, 0.0), Vec3(0.0, 0.0, -1.0)};
          }};
}

// Where the eye's ray meets the face's plane (its distance along the ray), if the ray's point
// in the picture lies inside the face's picture (by more than `margin` pixels).
std::optional<double> hit(const Camera& camera, const Primitive& face, const glm::dvec2& at, double margin) {
  std::vector<glm::dvec2> picture;
  for (const Vec3& p : face.points) picture.push_back(camera.to_picture(p));
  double area2 = 0.0;
  for (std::size_t i = 0; i < picture.size(); ++i) {
    const glm::dvec2 a = picture[i], b = picture[(i + 1) % picture.size()];
    area2 += a.x * b.y - b.x * a.y;
  }
  if (std::abs(area2) < 1e-9) return std::nullopt;
  for (std::size_t i = 0; i < picture.size(); ++i) {
    const glm::dvec2 a = picture[i], b = picture[(i + 1) % picture.size()];
    const double side = ((b.x - a.x) * (at.y - a.y) - (b.y - a.y) * (at.x - a.x)) / glm::length(b - a);
    if (side * (area2 > 0 ? 1.0 : -1.0) < margin) return std::nullopt;
  }
  Vec3 n(0.0);
  for (std::size_t i = 0; i < face.points.size(); ++i) n += glm::cross(face.points[i], face.points[(i + 1) % face.points.size()]);
  const Ray ray = camera.from_picture(at);
  return glm::dot(n, face.points[0] - ray.origin) / glm::dot(n, ray.direction);
}

double area(const std::vector<Vec3>& points) {
  Vec3 n(0.0);
  for (std::size_t i = 0; i < points.size(); ++i) n += glm::cross(points[i], points[(i + 1) % points.size()]);
  return 0.5 * glm::length(n);
}

Primitive triangle(const Vec3& a, const Vec3& b, const Vec3& c, std::size_t look) {
  return {Kind::Face, {a, b, c}, look, 0.0};
}

// Random triangles of about a unit across in a box in front of the eye: many cross.
std::vector<Primitive> randomTriangles(std::mt19937& random, std::size_t count, const Vec3& centre) {
  std::uniform_real_distribution<double> spread(-1.0, 1.0), size(-0.6, 0.6);
  std::vector<Primitive> faces;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 c = centre + Vec3(spread(random), spread(random), spread(random));
    faces.push_back(triangle(c + Vec3(size(random), size(random), size(random)),
                             c + Vec3(size(random), size(random), size(random)),
                             c + Vec3(size(random), size(random), size(random)), i));
  }
  return faces;
}

struct Comparison {
  std::size_t compared = 0;
  std::size_t different = 0;
};

// Paints the ordered pieces at sample points over the picture and compares with the nearest
// input face there (points near an edge are skipped).
Comparison paintedAgainstZBuffer(const Camera& camera, const std::vector<Primitive>& input,
                                 const std::vector<Primitive>& ordered, double half_width_px) {
  Comparison result;
  for (double y = -half_width_px; y <= half_width_px; y += half_width_px / 40.0) {
    for (double x = -half_width_px; x <= half_width_px; x += half_width_px / 40.0) {
      const glm::dvec2 at(x + 0.013, y + 0.007);
      // The z-buffer: the nearest input face, when clearly nearest and clearly inside.
      std::optional<std::size_t> nearest;
      double best = 1e300, second = 1e300;
      bool near_an_edge = false;
      for (const Primitive& f : input) {
        if (f.kind != Kind::Face) continue;
        const std::optional<double> t = hit(camera, f, at, 0.0);
        if (!t) {
          near_an_edge = near_an_edge || hit(camera, f, at, -0.05).has_value();
          continue;
        }
        near_an_edge = near_an_edge || !hit(camera, f, at, 0.05).has_value();
        if (*t < best) second = best, best = *t, nearest = f.look;
        else second = std::min(second, *t);
      }
      if (near_an_edge || (second - best) < 1e-6 * std::abs(best)) continue;
      // The painter: the last piece that covers the point.
      std::optional<std::size_t> painted;
      for (const Primitive& p : ordered)
        if (p.kind == Kind::Face && hit(camera, p, at, 1e-7)) painted = p.look;
      ++result.compared;
      result.different += painted != nearest;
    }
  }
  return result;
}

// The number of points compared (a floor on it keeps a test from passing on nothing: it varies
// with the compiler's random numbers, ~1000-1600 here); every one must show the z-buffer's face.
std::size_t expectPaintedAsZBuffer(const Camera& camera, const std::vector<Primitive>& input,
                                   const std::vector<Primitive>& ordered, double half_width_px) {
  const Comparison c = paintedAgainstZBuffer(camera, input, ordered, half_width_px);
  EXPECT_EQ(c.different, 0u) << "of " << c.compared << " points";
  return c.compared;
}

void expectPiecesCoverTheirFaces(const std::vector<Primitive>& input, const std::vector<Primitive>& ordered) {
  std::vector<double> covered(input.size(), 0.0);
  for (const Primitive& p : ordered)
    if (p.kind == Kind::Face) covered[p.look] += area(p.points);
  for (const Primitive& f : input)
    if (f.kind == Kind::Face) {
      EXPECT_NEAR(covered[f.look], area(f.points), 1e-9 * area(f.points)) << "face " << f.look;
    }
}

TEST(VectorFigureDepthOrder, CrossingTrianglesPaintAsAZBuffer) {
  std::mt19937 random(20261217);
  for (int round = 0; round < 6; ++round) {
    const std::vector<Primitive> input = randomTriangles(random, 40, Vec3(0.0, 0.0, -5.0));
    const std::vector<Primitive> ordered = backToFront(input, Projection::Perspective, perspective().to_picture,
                                                       perspective().from_picture);
    expectPiecesCoverTheirFaces(input, ordered);
    EXPECT_GT(expectPaintedAsZBuffer(perspective(), input, ordered, 40.0), 400u);
  }
}

TEST(VectorFigureDepthOrder, CrossingTrianglesUnderAParallelCamera) {
  std::mt19937 random(7);
  for (int round = 0; round < 4; ++round) {
    const std::vector<Primitive> input = randomTriangles(random, 40, Vec3(0.0, 0.0, -5.0));
    const std::vector<Primitive> ordered = backToFront(input, Projection::Parallel, parallel().to_picture,
                                                       parallel().from_picture);
    expectPiecesCoverTheirFaces(input, ordered);
    EXPECT_GT(expectPaintedAsZBuffer(parallel(), input, ordered, 200.0), 400u);
  }
}

// Three bars as a pinwheel: each end of a bar overlaps an end of the next, the near end of one
// over the far end of the other, so each bar is over the next and under the one before.
TEST(VectorFigureDepthOrder, ACycleOfThreeBarsIsCut) {
  std::vector<Primitive> input;
  for (std::size_t i = 0; i < 3; ++i) {
    const double turn = 2.0 * M_PI / 3.0 * static_cast<double>(i), c = std::cos(turn), s = std::sin(turn);
    const auto turned = [&](double x, double y, double z) { return Vec3(c * x - s * y, s * x + c * y, z); };
    // Along x from -1 (near) to 1 (far), y from 0.5 to 0.7.
    input.push_back({Kind::Face,
                     {turned(-1.0, 0.5, -4.8), turned(1.0, 0.5, -5.2), turned(1.0, 0.7, -5.2), turned(-1.0, 0.7, -4.8)},
                     i,
                     0.0});
  }
  // No order of the whole bars paints right.
  std::vector<std::size_t> order{0, 1, 2};
  do {
    const std::vector<Primitive> whole{input[order[0]], input[order[1]], input[order[2]]};
    EXPECT_GT(paintedAgainstZBuffer(perspective(), input, whole, 40.0).different, 0u);
  } while (std::next_permutation(order.begin(), order.end()));
  const std::vector<Primitive> ordered = backToFront(input, Projection::Perspective, perspective().to_picture,
                                                     perspective().from_picture);
  EXPECT_GT(ordered.size(), input.size()) << "a cycle needs a cut";
  expectPiecesCoverTheirFaces(input, ordered);
  EXPECT_GT(expectPaintedAsZBuffer(perspective(), input, ordered, 40.0), 100u);
}

// A face partly behind the eye: the order comes from the tree (no picture for such points).
TEST(VectorFigureDepthOrder, AFacePartlyBehindTheEyeIsOrderedByTheTree) {
  std::mt19937 random(99);
  std::vector<Primitive> input = randomTriangles(random, 30, Vec3(0.0, 0.0, -5.0));
  // Far off to the side, reaching behind the eye: it covers none of the sampled picture.
  input.push_back(triangle(Vec3(40, 0, 1), Vec3(41, 0, -3), Vec3(40, 1, -3), input.size()));
  const std::vector<Primitive> ordered = backToFront(input, Projection::Perspective, perspective().to_picture,
                                                     perspective().from_picture);
  expectPiecesCoverTheirFaces(input, ordered);
  input.pop_back();
  std::vector<Primitive> seen;
  for (const Primitive& p : ordered)
    if (p.look != input.size()) seen.push_back(p);
  EXPECT_GT(expectPaintedAsZBuffer(perspective(), input, seen, 40.0), 400u);
}

// Lines through the faces: each piece of a line comes after the faces behind its middle and
// before the faces in front of it.
TEST(VectorFigureDepthOrder, LinesAreCutWhereTheyPassThroughFaces) {
  std::mt19937 random(5);
  std::vector<Primitive> input = randomTriangles(random, 30, Vec3(0.0, 0.0, -5.0));
  const std::size_t faces = input.size();
  std::uniform_real_distribution<double> spread(-1.2, 1.2);
  for (std::size_t i = 0; i < 20; ++i) {
    const Vec3 a(spread(random), spread(random), -5.0 + spread(random)), b(spread(random), spread(random), -5.0 + spread(random));
    input.push_back({Kind::Segment, {a, b}, faces + i, 1.5});
  }
  const Camera camera = perspective();
  const std::vector<Primitive> ordered = backToFront(input, camera.projection, camera.to_picture, camera.from_picture);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < ordered.size(); ++k) {
    if (ordered[k].kind != Kind::Segment) continue;
    const Vec3 middle = 0.5 * (ordered[k].points[0] + ordered[k].points[1]);
    const glm::dvec2 at = camera.to_picture(middle);
    const double distance = glm::length(middle);  // along its ray from the eye
    for (std::size_t j = 0; j < ordered.size(); ++j) {
      if (ordered[j].kind != Kind::Face) continue;
      const std::optional<double> t = hit(camera, ordered[j], at, 0.05);
      if (!t) continue;
      const double face_distance = *t * glm::length(camera.from_picture(at).direction);
      if (std::abs(face_distance - distance) < 1e-6) continue;
      if (face_distance > distance) {
        EXPECT_LT(j, k) << "a face behind the line is drawn after it";
      } else {
        EXPECT_GT(j, k) << "a face in front of the line is drawn before it";
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 20u);
}

// A line drawn on a tilted face (in its plane) comes after the face, whatever their depths.
TEST(VectorFigureDepthOrder, ALineOnAFaceComesAfterIt) {
  const Vec3 a(-1.0, -1.0, -4.0), b(1.0, -1.0, -6.0), c(0.0, 1.0, -5.0);  // tilted: depth 4 to 6
  const Vec3 n = glm::cross(b - a, c - a);
  const auto onPlane = [&](double x, double y) {  // the point of the plane at (x, y)
    return Vec3(x, y, a.z - (n.x * (x - a.x) + n.y * (y - a.y)) / n.z);
  };
  const Camera camera = perspective();
  for (int flip = 0; flip < 2; ++flip) {
    std::vector<Primitive> input;
    // The line runs from inside the face to beyond its far corner (so its far end is farther
    // than any point of the face), or back.
    const Vec3 from = onPlane(0.0, -0.6), to = onPlane(1.6, -0.9);
    input.push_back({Kind::Segment, {flip ? to : from, flip ? from : to}, 0, 1.5});
    input.push_back({Kind::Face, {a, b, c}, 1, 0.0});
    const std::vector<Primitive> ordered = backToFront(input, camera.projection, camera.to_picture, camera.from_picture);
    std::vector<std::size_t> looks;
    for (const Primitive& p : ordered) looks.push_back(p.look);
    const auto at = [&](std::size_t look) { return std::find(looks.begin(), looks.end(), look) - looks.begin(); };
    EXPECT_LT(at(1), at(0)) << "the line on the face comes after it";
  }
}

TEST(VectorFigureDepthOrder, SameInputSameOutput) {
  std::mt19937 random(3);
  const std::vector<Primitive> input = randomTriangles(random, 40, Vec3(0.0, 0.0, -5.0));
  const Camera camera = perspective();
  const std::vector<Primitive> a = backToFront(input, camera.projection, camera.to_picture, camera.from_picture);
  const std::vector<Primitive> b = backToFront(input, camera.projection, camera.to_picture, camera.from_picture);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].look, b[i].look);
    EXPECT_EQ(a[i].points, b[i].points);
  }
}

}  // namespace depth_order_test
