#pragma once
// The painter's order of one renderer's 3D primitives, with the cuts it needs: surfaces that
// cross or interlock (an axis through a wing, a line through a translucent disc, three bars
// each over the next) are drawn right, which no sort of whole primitives by depth can do.
// Newell, Newell and Sancha's depth sort (1972) orders them and cuts only where pictures
// overlap and the order needs it; a binary space partitioning tree (Fuchs, Kedem and Naylor,
// 1980) is the fallback, always right but with more pieces, for points behind the eye and the
// rare cycle the sort cannot open. Eye coordinates: the camera at the origin looking along -z.
// No VTK, no Qt.

#include <rotlab/types.hpp>

#include <glm/vec2.hpp>

#include <cstddef>
#include <functional>
#include <vector>

namespace rotlab::ui::depth {

struct Primitive {
  enum class Kind { Face, Segment, Marker };
  Kind kind = Kind::Face;
  std::vector<Vec3> points;  // Face: a convex polygon (>= 3; one not in a plane goes in as a fan
                             // of triangles); Segment: its 2 ends; Marker: 1 point
  std::size_t look = 0;      // the caller's index of its colour, width...; every piece keeps it
  double reach_px = 1.0;     // how far beyond its picture it paints (half a line's width, antialiasing)
};

/// Where an eye-space point lands in the picture (pixels).
using ToPicture = std::function<glm::dvec2(const Vec3& eye)>;

/// The eye's ray through a point of the picture (eye coordinates; points along it at
/// growing parameter lie farther away).
struct Ray {
  Vec3 origin;
  Vec3 direction;
};
using FromPicture = std::function<Ray(const glm::dvec2& picture)>;

enum class Projection { Perspective, Parallel };

/// The primitives and the pieces they are cut into, in an order in which each one drawn over
/// the ones before it hides exactly what it hides on screen (back to front). Lines and markers
/// in a face's plane come after the face; overlapping faces in one plane keep their given order
/// when the tree orders them (the depth sort orders them by depth, as a z-buffer would tie).
/// Faces of (nearly) no area are left out: they draw nothing. The same input gives the same
/// output (the tree's choices are pseudo-random with a fixed seed).
std::vector<Primitive> backToFront(std::vector<Primitive> primitives, Projection projection,
                                   const ToPicture& to_picture, const FromPicture& from_picture);

}  // namespace rotlab::ui::depth
